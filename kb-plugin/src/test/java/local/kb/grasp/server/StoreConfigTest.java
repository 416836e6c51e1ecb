package local.kb.grasp.server;

import org.junit.jupiter.api.Test;

import java.nio.file.Path;
import java.util.Map;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

class StoreConfigTest {

    @Test
    void defaults() {
        StoreConfig c = StoreConfig.from(name -> null);
        assertEquals("127.0.0.1", c.host());
        assertEquals(7200, c.port());
        assertEquals(Path.of("data"), c.dataDir());
        assertEquals(Path.of("ontologies"), c.ontologiesDir());
        assertEquals(30, c.queryTimeoutSeconds());
        assertEquals(64L * 1024 * 1024, c.maxBodyBytes());
        assertEquals(Set.of(), c.corsOrigins());
        assertEquals(8, c.threads());
        assertEquals(Set.of(), c.allowedHosts());
    }

    @Test
    void fromValues() {
        Map<String, String> env = Map.of("HOST", "0.0.0.0", "PORT", "8080", "DATA_DIR", "/tmp/d",
                "ONTOLOGIES_DIR", "/tmp/o", "STATIC_DIR", "/tmp/s", "QUERY_TIMEOUT_SECONDS", "5",
                "MAX_BODY_BYTES", "1024", "CORS_ORIGINS", "http://a:1, http://b:2/ ,", "HTTP_THREADS", "3",
                "ALLOWED_HOSTS", " kb.Lab.example, .robots.example ,");
        StoreConfig c = StoreConfig.from(env::get);
        assertEquals("0.0.0.0", c.host());
        assertEquals(8080, c.port());
        assertEquals(Path.of("/tmp/d"), c.dataDir());
        assertEquals(Path.of("/tmp/o"), c.ontologiesDir());
        assertEquals(Path.of("/tmp/s"), c.staticDir());
        assertEquals(5, c.queryTimeoutSeconds());
        assertEquals(1024, c.maxBodyBytes());
        assertEquals(Set.of("http://a:1", "http://b:2"), c.corsOrigins());
        assertEquals(3, c.threads());
        assertEquals(Set.of("kb.lab.example", ".robots.example"), c.allowedHosts());
    }

    @Test
    void planningRoom() {
        StoreConfig.PlanningLimits dflt = StoreConfig.from(name -> null).planning();
        // by hand: half the cores plan, at least one; eight wait
        assertEquals(Math.max(1, Runtime.getRuntime().availableProcessors() / 2), dflt.workers());
        assertEquals(8, dflt.queue());
        StoreConfig c = StoreConfig.from(Map.of("PLAN_WORKERS", "3", "PLAN_QUEUE", "0")::get);
        assertEquals(new StoreConfig.PlanningLimits(3, 0), c.planning());
        assertEquals("PLAN_WORKERS must be >= 1", assertThrows(IllegalArgumentException.class,
                () -> StoreConfig.from(Map.of("PLAN_WORKERS", "0")::get)).getMessage());
        assertEquals("PLAN_QUEUE must be a number, got 'many'", assertThrows(IllegalArgumentException.class,
                () -> StoreConfig.from(Map.of("PLAN_QUEUE", "many")::get)).getMessage());
    }

    @Test
    void systemPropertiesWin() {
        System.setProperty("QUERY_TIMEOUT_SECONDS", "7");
        try {
            assertEquals(7, StoreConfig.fromEnvironment().queryTimeoutSeconds());
        } finally {
            System.clearProperty("QUERY_TIMEOUT_SECONDS");
        }
    }

    @Test
    void invalidValuesAreExplained() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> StoreConfig.from(Map.of("PORT", "http")::get));
        assertEquals("PORT must be a number, got 'http'", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> StoreConfig.from(Map.of("QUERY_TIMEOUT_SECONDS", "0")::get));
    }
}
