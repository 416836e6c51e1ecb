package local.kb.grasp.server;

import java.nio.file.Path;
import java.util.Locale;
import java.util.function.Function;

/**
 * Where the STEP importer ({@code step-import/}, Python on OpenCascade) is and when its worker
 * starts. Read like {@link StoreConfig}: a system property of the same name (tests) or else the
 * environment variable. Its own record so that the store's configuration stays as it is.
 *
 * @param directory {@code STEP_IMPORT_DIR}: the step-import folder (default ./step-import)
 * @param python    {@code STEP_IMPORT_PYTHON}: the interpreter with OpenCascade (default the
 *                  folder's .venv, which npm start creates)
 * @param mode      {@code STEP_IMPORT}: {@code on} (default: the worker starts in the background
 *                  at start-up, so the first file does not wait for OpenCascade to load),
 *                  {@code lazy} (on the first file), {@code off} (POST /import/step answers 503)
 * @param queue     {@code STEP_QUEUE}: how many files may wait while the one converter works (default
 *                  4); a file beyond them is answered 503 with {@code Retry-After} at once, not after
 *                  waiting out its time limit behind a queue that only grows
 */
public record StepImportConfig(Path directory, Path python, Mode mode, int queue) {

    public enum Mode { ON, LAZY, OFF }

    public static final int DEFAULT_QUEUE = 4;

    public StepImportConfig {
        if (queue < 0) throw new IllegalArgumentException("STEP_QUEUE must be >= 0, got " + queue);
    }

    public StepImportConfig(Path directory, Path python, Mode mode) {
        this(directory, python, mode, DEFAULT_QUEUE);
    }

    public static StepImportConfig fromEnvironment() {
        return from(Settings::get);
    }

    public static StepImportConfig from(Function<String, String> lookup) {
        Function<String, String> get = name -> {
            String v = lookup.apply(name);
            return v == null || v.isBlank() ? null : v.trim();
        };
        // absolute: the worker runs in this folder, and a relative interpreter path would then resolve from there
        Path directory = Path.of(get.apply("STEP_IMPORT_DIR") != null ? get.apply("STEP_IMPORT_DIR") : "step-import")
                .toAbsolutePath().normalize();
        String python = get.apply("STEP_IMPORT_PYTHON");
        String mode = get.apply("STEP_IMPORT");
        Mode m;
        try {
            m = mode == null ? Mode.ON : Mode.valueOf(mode.toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("STEP_IMPORT must be on, lazy or off, got '" + mode + "'");
        }
        String queueText = get.apply("STEP_QUEUE");
        int queue;
        try {
            queue = queueText == null ? DEFAULT_QUEUE : Integer.parseInt(queueText);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("STEP_QUEUE must be a whole number, got '" + queueText + "'");
        }
        return new StepImportConfig(directory, python != null ? Path.of(python).toAbsolutePath() : venvPython(directory), m, queue);
    }

    /** The interpreter of {@code directory/.venv} (Scripts\python.exe on Windows). */
    static Path venvPython(Path directory) {
        boolean windows = System.getProperty("os.name", "").toLowerCase(Locale.ROOT).startsWith("windows");
        return windows ? directory.resolve(".venv").resolve("Scripts").resolve("python.exe")
                : directory.resolve(".venv").resolve("bin").resolve("python");
    }
}
