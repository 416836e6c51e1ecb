package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;

/** The progress registry's bounds, on a clock the test turns (ten minutes need not pass for real). */
class ConversionProgressTest {
    private long now = 1_000;
    private final ConversionProgress registry = new ConversionProgress(() -> now);

    private static String id(int k) {
        return String.format("conversion-%04d", k);
    }

    @Test
    void aConversionIsForgottenTenMinutesAfterItsLastChange() {
        ConversionProgress.Tracker running = registry.start(id(1));
        now += ConversionProgress.KEEP_NANOS - 1;
        running.starting(); // a change: the ten minutes begin again
        now += ConversionProgress.KEEP_NANOS;
        assertEquals("starting", registry.find(id(1)).orElseThrow().stage());
        running.finished(true);
        now += ConversionProgress.KEEP_NANOS + 1;
        assertTrue(registry.find(id(1)).isEmpty());
    }

    @Test
    void aHundredAreKeptAndTheOldestFinishedMakesRoomFirst() {
        for (int k = 0; k < ConversionProgress.MAX_ENTRIES; k++) {
            ConversionProgress.Tracker t = registry.start(id(k));
            if (k == 5 || k == 7) t.finished(false);
            now += 1;
        }
        registry.start(id(100));
        assertTrue(registry.find(id(5)).isEmpty(), "the oldest finished one goes");
        assertEquals("receiving", registry.find(id(0)).orElseThrow().stage(), "a running one stays");
        registry.start(id(101));
        assertTrue(registry.find(id(7)).isEmpty());
        registry.start(id(102));
        assertTrue(registry.find(id(0)).isEmpty(), "with none finished, the oldest goes");
        assertEquals("receiving", registry.find(id(102)).orElseThrow().stage());
    }

    @Test
    void anIdOfARunningConversionIsNotTakenOverButOneOfAFinishedOneIs() {
        ConversionProgress.Tracker first = registry.start(id(1));
        ApiException e = assertThrows(ApiException.class, () -> registry.start(id(1)));
        assertEquals(409, e.status);
        first.finished(true);
        now += TimeUnit.SECONDS.toNanos(3);
        registry.start(id(1));
        ConversionProgress.State again = registry.find(id(1)).orElseThrow();
        assertEquals("receiving", again.stage());
        assertEquals(0.0, again.toJson(now).get("seconds").asDouble(), "a new conversion, a new clock");
    }

    @Test
    void theEndIsTheEndAndItsSecondsStop() {
        ConversionProgress.Tracker t = registry.start(id(1));
        now += TimeUnit.MILLISECONDS.toNanos(2500);
        t.finished(false);
        // a progress line of a worker stopped at the time limit, read after the request failed
        t.converting(new com.fasterxml.jackson.databind.ObjectMapper().createObjectNode().put("stage", "writing"));
        now += TimeUnit.SECONDS.toNanos(60);
        ConversionProgress.State s = registry.find(id(1)).orElseThrow();
        assertEquals("failed", s.stage());
        assertEquals(2.5, s.toJson(now).get("seconds").asDouble());
    }

    @Test
    void idsAreShortTokensOfLettersDigitsAndDashes() {
        for (String good : new String[]{"abcdEFGH", "0123-4567-89ab", "x".repeat(64)}) {
            assertEquals(good, ConversionProgress.checkId("id", good));
        }
        for (String bad : new String[]{null, "", "seven77", "x".repeat(65), "with space", "dot.ted-id", "under_score", "ümlaut-id"}) {
            assertEquals(400, assertThrows(ApiException.class, () -> ConversionProgress.checkId("id", bad)).status, bad);
        }
    }
}
