package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;

/** The bound on the requests that run at once: two places, a third request waits until one steps aside. */
class RunningRequestsTest {

    @Test
    void aThirdRequestWaitsUntilOneStepsAsideAndLeavingTwiceFreesOnce() throws Exception {
        RunningRequests running = new RunningRequests(2);
        CountDownLatch stepAside = new CountDownLatch(1), done = new CountDownLatch(1);
        CountDownLatch entered = new CountDownLatch(2);
        CompletableFuture<Void> a = request(running, entered, stepAside, done, true);
        CompletableFuture<Void> b = request(running, entered, new CountDownLatch(0), done, false);
        assertTrue(entered.await(10, TimeUnit.SECONDS));
        assertEquals(0, running.free());
        CountDownLatch third = new CountDownLatch(1);
        CompletableFuture<Void> c = request(running, third, new CountDownLatch(0), new CountDownLatch(0), false);
        assertFalse(third.await(200, TimeUnit.MILLISECONDS), "the third waits for a place");
        stepAside.countDown(); // a goes into a room of its own
        assertTrue(third.await(10, TimeUnit.SECONDS), "its place went to the third");
        c.get(10, TimeUnit.SECONDS);
        done.countDown();
        a.get(10, TimeUnit.SECONDS);
        b.get(10, TimeUnit.SECONDS);
        assertEquals(2, running.free(), "a stepped aside and left: its place was freed once");
    }

    private static CompletableFuture<Void> request(RunningRequests running, CountDownLatch entered, CountDownLatch stepAside,
            CountDownLatch done, boolean steps) {
        return CompletableFuture.runAsync(() -> {
            try {
                running.enter();
                try {
                    entered.countDown();
                    if (steps) {
                        stepAside.await(10, TimeUnit.SECONDS);
                        running.stepAside();
                    }
                    done.await(10, TimeUnit.SECONDS);
                } finally {
                    running.leave();
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, runnable -> new Thread(runnable).start());
    }
}
