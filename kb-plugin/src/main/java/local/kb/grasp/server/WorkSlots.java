package local.kb.grasp.server;

import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.io.IOException;

/**
 * A room of its own for one kind of heavy request: at most {@code workers} run at once, at most
 * {@code queue} more wait for a place (first come, first served), and a request beyond that is answered
 * 503 at once, with {@code Retry-After}. Without it, every plan takes an HTTP thread and a share of the
 * cores, so that with a few operators planning at once reads, annotation and deletes slow down with them
 * and each plan runs into its time limit; with it the other requests keep the threads and the cores, and
 * a plan that cannot start soon says so instead of failing after 30 s.
 */
final class WorkSlots {
    /** The longest {@code Retry-After} advised: beyond it a guess says little. */
    static final int MAX_RETRY_AFTER_SECONDS = 60;

    private final String what;
    private final String settings;
    private final int workers;
    private final int queue;
    private final Semaphore places;
    private final AtomicInteger waiting = new AtomicInteger();
    /** The mean running time of the recent requests (exponentially weighted), for Retry-After; 0 before the first. */
    private volatile double meanSeconds;

    /**
     * @param what     what runs here, as the busy answer names it ("grasp plans")
     * @param settings the settings that size it, as the busy answer says so ("PLAN_WORKERS, PLAN_QUEUE set how many")
     */
    WorkSlots(String what, String settings, int workers, int queue) {
        if (workers < 1) throw new IllegalArgumentException("at least one worker, got " + workers);
        if (queue < 0) throw new IllegalArgumentException("a queue of 0 or more, got " + queue);
        this.what = what;
        this.settings = settings;
        this.workers = workers;
        this.queue = queue;
        this.places = new Semaphore(workers, true);
    }

    /** What runs in a place (a request's work: it may fail on the connection). */
    interface Work<T> {
        T run() throws IOException;
    }

    /**
     * Runs {@code work} in a place, waiting for one at most {@code waitSeconds}.
     *
     * @throws ApiException 503 with Retry-After when all places are taken and the queue is full, or the wait
     *                      ran out; the work has not started then
     */
    <T> T run(int waitSeconds, Work<T> work) throws IOException {
        return run(waitSeconds, () -> {}, work);
    }

    /** As {@link #run(int, Work)}; {@code onQueued} hears when the request has to wait for a place. */
    <T> T run(int waitSeconds, Runnable onQueued, Work<T> work) throws IOException {
        acquire(waitSeconds, onQueued);
        long start = System.nanoTime();
        try {
            return work.run();
        } finally {
            record((System.nanoTime() - start) / 1e9);
            places.release();
        }
    }

    private void acquire(int waitSeconds, Runnable onQueued) {
        // tryAcquire(0, …), not tryAcquire(): a request must not pass those already waiting
        try {
            if (places.tryAcquire(0, TimeUnit.NANOSECONDS)) return;
            if (waiting.incrementAndGet() > queue) {
                waiting.decrementAndGet();
                throw busy("all " + workers + " running and " + queue + " waiting");
            }
            try {
                onQueued.run();
                if (!places.tryAcquire(waitSeconds, TimeUnit.SECONDS)) {
                    throw busy("none of the " + workers + " running finished within " + waitSeconds + " s");
                }
            } finally {
                waiting.decrementAndGet();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new ApiException(503, "interrupted while waiting for a place among the " + what);
        }
    }

    private ApiException busy(String why) {
        int after = retryAfterSeconds();
        return new ApiException(503, "the server is busy with other " + what + " (" + why + "; " + settings
                + "): nothing was changed, try again in " + after + " s").retryAfter(after);
    }

    /** How long until a place is likely free: the queue ahead, worked off by all workers at the recent pace. */
    int retryAfterSeconds() {
        double mean = meanSeconds > 0 ? meanSeconds : 1;
        double seconds = mean * (waiting.get() + 1) / workers;
        return (int) Math.max(1, Math.min(MAX_RETRY_AFTER_SECONDS, Math.ceil(seconds)));
    }

    private void record(double seconds) {
        double m = meanSeconds;
        meanSeconds = m == 0 ? seconds : 0.7 * m + 0.3 * seconds;
    }

    /** Requests waiting for a place now (tests wait for a request to queue). */
    int waiting() {
        return waiting.get();
    }
}
