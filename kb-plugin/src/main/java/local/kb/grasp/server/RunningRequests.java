package local.kb.grasp.server;

import java.util.concurrent.Semaphore;

/**
 * How many requests run at once besides the heavy rooms ({@link WorkSlots}: grasp plans, STEP files):
 * HTTP_THREADS of them (queries, uploads, annotation, deletes), the others wait their turn, first come,
 * first served. A request that goes into a room steps aside and frees its place for the others. The
 * server has more threads than that (one for each place and waiting place of the rooms, see
 * {@link KnowledgeBaseServer#httpThreads}), so that plans waiting for their room never take the threads of
 * reads; without this bound those threads would all run reads at once, and on a few cores every request
 * would slow down together (the load benchmark's deletes then ran into their time limits).
 */
final class RunningRequests {
    private final Semaphore places;
    /** Whether the request this thread handles holds a place (a thread handles one request at a time). */
    private final ThreadLocal<Boolean> holds = ThreadLocal.withInitial(() -> false);

    RunningRequests(int places) {
        this.places = new Semaphore(places, true);
    }

    /** Waits for a place for the request this thread is about to handle. */
    void enter() throws InterruptedException {
        places.acquire();
        holds.set(true);
    }

    /** The request goes into a room of its own: its place is free for others (no-op when it holds none). */
    void stepAside() {
        if (holds.get()) {
            holds.set(false);
            places.release();
        }
    }

    /** The request is done. */
    void leave() {
        stepAside();
    }

    /** Places free now (tests). */
    int free() {
        return places.availablePermits();
    }
}
