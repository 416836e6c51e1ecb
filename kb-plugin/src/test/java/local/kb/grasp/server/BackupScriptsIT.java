package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.impl.LinkedHashModel;
import org.eclipse.rdf4j.model.util.Models;
import org.eclipse.rdf4j.query.QueryResults;
import org.eclipse.rdf4j.repository.RepositoryConnection;
import org.eclipse.rdf4j.repository.sail.SailRepository;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The operator's commands as the README gives them, after {@code package} (they use the built
 * kb-server.jar): {@code npm run backup} against a running server, {@code npm run restore} into a
 * stopped store; the restored store equals what was uploaded (StoreBackupTest's data).
 */
class BackupScriptsIT {
    @TempDir
    Path tmp;

    @Test
    void theNpmScriptsBackUpARunningServerAndRestoreIntoAStoppedOne() throws Exception {
        Model original = StoreBackupTest.original();
        Path file = tmp.resolve("from-the-server.trig");
        Path root = Path.of(System.getProperty("project.root", "..")).toAbsolutePath().normalize();
        try (ServerFixture f = new ServerFixture(c -> c.withOntologiesDir(tmp.resolve("none")))) {
            assertEquals(204, f.upload("text/turtle", StoreBackupTest.DATA).statusCode());
            assertEquals(204, f.upload("application/trig", StoreBackupTest.GRAPH).statusCode());
            Run backup = node(root, List.of("scripts/backup.mjs", file.toString()),
                    "KB_URL", f.server.baseUri().toString().replaceAll("/$", ""));
            assertEquals(0, backup.exit(), backup.output());
            assertTrue(backup.output().contains("Backed up " + original.size() + " statements"), backup.output());
        }
        Path dataDir = tmp.resolve("restored-data");
        Run refused = node(root, List.of("scripts/restore.mjs", file.toString()), "DATA_DIR", dataDir.toString());
        assertNotEquals(0, refused.exit(), "without --yes and without a terminal nothing is replaced: " + refused.output());
        Run restore = node(root, List.of("scripts/restore.mjs", file.toString(), "--yes"), "DATA_DIR", dataDir.toString());
        assertEquals(0, restore.exit(), restore.output());
        SailRepository restored = KnowledgeBaseStore.open(dataDir.resolve(StoreConfig.REPOSITORY_ID));
        try (RepositoryConnection c = restored.getConnection()) {
            Model now = new LinkedHashModel(QueryResults.asList(c.getStatements(null, null, null, false)));
            assertTrue(Models.isomorphic(original, now), restore.output());
        } finally {
            restored.shutDown();
        }
    }

    record Run(int exit, String output) {
    }

    private static Run node(Path root, List<String> args, String envName, String envValue) throws IOException, InterruptedException {
        List<String> command = new ArrayList<>(List.of("node"));
        command.addAll(args);
        ProcessBuilder pb = new ProcessBuilder(command).directory(root.toFile()).redirectErrorStream(true);
        pb.environment().put(envName, envValue);
        pb.environment().putIfAbsent("KB_URL", "http://127.0.0.1:1"); // no server there: the restore may go ahead
        pb.environment().put("INIT_CWD", root.toString());
        Process p = pb.start();
        p.getOutputStream().close(); // no terminal: the restore must not wait for an answer
        String output = new String(p.getInputStream().readAllBytes());
        if (!p.waitFor(180, TimeUnit.SECONDS)) p.destroyForcibly();
        return new Run(p.exitValue(), output);
    }
}
