package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

/**
 * The STEP files of step_import.samples (made with OpenCascade by the importer's own Python
 * environment, once per test JVM), and the check that this environment exists: without it the
 * STEP tests fail with a message saying how to make it, instead of silently testing nothing.
 */
final class StepSamples {
    private static Path dir;

    private StepSamples() {}

    static StepImportConfig config() {
        StepImportConfig config = StepImportConfig.fromEnvironment();
        if (!Files.isRegularFile(config.python())) {
            fail("The STEP importer's Python environment is missing (" + config.python() + "). "
                    + "`npm test` creates it before running Maven; on its own: `node scripts/step-import-env.mjs`.");
        }
        return config;
    }

    /** e.g. {@code file("block.step")}: a file written by {@code python -m step_import.samples}. */
    static synchronized Path file(String name) {
        if (dir == null) {
            StepImportConfig config = config();
            try {
                Path out = Files.createTempDirectory("step-samples");
                Process p = new ProcessBuilder(config.python().toString(), "-m", "step_import.samples", out.toString())
                        .directory(config.directory().toFile()).redirectErrorStream(true)
                        .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
                if (!p.waitFor(300, TimeUnit.SECONDS) || p.exitValue() != 0) fail("python -m step_import.samples failed");
                out.toFile().deleteOnExit();
                dir = out;
            } catch (IOException e) {
                fail("cannot make the STEP samples: " + e.getMessage());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                fail("interrupted");
            }
        }
        Path f = dir.resolve(name);
        if (!Files.isRegularFile(f)) fail("no STEP sample " + name + " in " + dir);
        return f;
    }

    /** A benchmark part of step_import.samples (e.g. "bench-bsplines-160.step"), made on first use. */
    static synchronized Path benchFile(String name) {
        Path f = file("block.step").resolveSibling(name);
        if (Files.isRegularFile(f)) return f;
        StepImportConfig config = config();
        String script = "import sys\nfrom step_import import samples\nfrom step_import.quiet import claim_stdout\nclaim_stdout()\n"
                + "open(sys.argv[2], 'wb').write(samples.BENCH_PARTS[sys.argv[1]]())\n";
        try {
            Process p = new ProcessBuilder(config.python().toString(), "-c", script, name, f.toString())
                    .directory(config.directory().toFile()).redirectErrorStream(true)
                    .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            if (!p.waitFor(300, TimeUnit.SECONDS) || p.exitValue() != 0) fail("making the benchmark part " + name + " failed");
            f.toFile().deleteOnExit();
        } catch (IOException e) {
            fail("cannot make the benchmark part " + name + ": " + e.getMessage());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            fail("interrupted");
        }
        return f;
    }

    static byte[] bytes(String name) {
        try {
            return Files.readAllBytes(name.startsWith("bench-") ? benchFile(name) : file(name));
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }
}
