package local.kb.grasp.server;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.function.LongSupplier;
import java.util.regex.Pattern;

/**
 * How far each STEP conversion is, under the id its client named it with
 * ({@code POST /import/step?progress=<id>}), for {@code GET /import/step/progress?id=<id>}: a large
 * file converts for tens of seconds, and the GUI shows the converter's stage and counts meanwhile.
 *
 * <p>A conversion goes through {@code receiving} (the file arrives), {@code queued} (another file is
 * being converted: the worker converts one at a time), {@code starting} (the worker loads
 * OpenCascade), the worker's own stages ({@code reading}, {@code joining faces}, {@code meshing},
 * {@code writing}, with faces done of all faces; step_import/progress.py), and ends {@code done}
 * or {@code failed}. Nothing else of the request is kept: no file name, no error text.
 *
 * <p>Bounded, because any client may name conversions: at most {@link #MAX_ENTRIES} ids (the oldest
 * finished one makes room first), each forgotten {@link #KEEP_NANOS} after its last change.
 */
final class ConversionProgress {
    /** A client's name for its conversion: short, and nothing that needs escaping anywhere. */
    static final Pattern ID = Pattern.compile("[A-Za-z0-9-]{8,64}");
    static final int MAX_ENTRIES = 100;
    static final long KEEP_NANOS = TimeUnit.MINUTES.toNanos(10);
    /** What the worker may name a stage: its stages are words (a longer or odder line is not relayed). */
    private static final Pattern WORKER_STAGE = Pattern.compile("[a-z][a-z ]{0,39}");

    /** What a conversion tells while it runs: StepWorker calls these, in this order, on its own threads. */
    interface Listener {
        Listener NONE = new Listener() {};

        /** The worker is converting another file; this one waits its turn. */
        default void queued() {}

        /** The worker is not running and is being started for this file. */
        default void starting() {}

        /** A progress line of the worker: {"stage", "part", "parts", "done", "total"}. */
        default void converting(JsonNode state) {}
    }

    /** One conversion's state; -1 where a number is not known. */
    record State(String stage, int part, int parts, long done, long total, long startedNanos, long changedNanos, boolean finished) {

        ObjectNode toJson(long nowNanos) {
            ObjectNode json = JsonNodeFactory.instance.objectNode();
            json.put("stage", stage);
            if (parts > 0) {
                json.put("part", part);
                json.put("parts", parts);
            }
            if (total >= 0 && done >= 0) {
                json.put("done", done);
                json.put("total", total);
                json.put("fraction", total == 0 ? 1.0 : Math.min(1.0, (double) done / total));
            }
            // a finished conversion took the time it took
            long end = finished ? changedNanos : nowNanos;
            json.put("seconds", Math.round((end - startedNanos) / 1e8) / 10.0);
            json.put("queued", stage.equals("queued"));
            return json;
        }
    }

    /** The conversion of one request: what the handler and the worker say about it. */
    final class Tracker implements Listener {
        private volatile State state;

        private Tracker(long now) {
            state = new State("receiving", 0, 0, -1, -1, now, now, false);
        }

        @Override
        public void queued() {
            stage("queued");
        }

        @Override
        public void starting() {
            stage("starting");
        }

        @Override
        public void converting(JsonNode line) {
            String stage = line.path("stage").asText("");
            if (!WORKER_STAGE.matcher(stage).matches()) return;
            update(stage, line.path("part").asInt(0), line.path("parts").asInt(0), line.path("done").asLong(-1),
                    line.path("total").asLong(-1), false);
        }

        /** The request has its answer: the file converted, or refused or failed. */
        void finished(boolean converted) {
            update(converted ? "done" : "failed", 0, 0, -1, -1, true);
        }

        private void stage(String name) {
            update(name, 0, 0, -1, -1, false);
        }

        /** A line the worker sent before it was stopped may be read after the request failed: the end stays the end. */
        private synchronized void update(String stage, int part, int parts, long done, long total, boolean finished) {
            State s = state;
            if (s.finished()) return;
            state = new State(stage, part, parts, done, total, s.startedNanos(), clock.getAsLong(), finished);
        }

        State state() {
            return state;
        }
    }

    private final LongSupplier clock;
    private final Map<String, Tracker> conversions = new LinkedHashMap<>();

    ConversionProgress() {
        this(System::nanoTime);
    }

    /** {@code clock}: nanoseconds, as {@link System#nanoTime()} (tests pass their own). */
    ConversionProgress(LongSupplier clock) {
        this.clock = clock;
    }

    /** 400 unless {@code id} is a well-formed id. */
    static String checkId(String parameter, String id) {
        if (id == null || !ID.matcher(id).matches()) {
            throw ApiException.badRequest("parameter '" + parameter + "' must be 8 to 64 characters of A-Z, a-z, 0-9 and '-'"
                    + (id == null ? "" : ", got '" + printable(id) + "'"));
        }
        return id;
    }

    /** Registers a conversion under {@code id}; 409 while another conversion of that id runs. */
    synchronized Tracker start(String id) {
        forgetExpired();
        Tracker running = conversions.get(id);
        if (running != null && !running.state().finished()) {
            throw new ApiException(409, "another conversion is running under the progress id '" + id + "'; name this one with a new random id");
        }
        conversions.remove(id);
        if (conversions.size() >= MAX_ENTRIES) conversions.remove(oldest());
        Tracker tracker = new Tracker(clock.getAsLong());
        conversions.put(id, tracker);
        return tracker;
    }

    /** The state of the conversion named {@code id}, empty when there is none (not yet, or no longer). */
    synchronized Optional<State> find(String id) {
        forgetExpired();
        Tracker t = conversions.get(id);
        return t == null ? Optional.empty() : Optional.of(t.state());
    }

    long now() {
        return clock.getAsLong();
    }

    private void forgetExpired() {
        long now = clock.getAsLong();
        conversions.values().removeIf(t -> now - t.state().changedNanos() > KEEP_NANOS);
    }

    /** The id to forget for room: the first registered of the finished ones, else the first registered. */
    private String oldest() {
        for (Map.Entry<String, Tracker> e : conversions.entrySet()) {
            if (e.getValue().state().finished()) return e.getKey();
        }
        return conversions.keySet().iterator().next();
    }

    private static String printable(String s) {
        String t = s.length() > 80 ? s.substring(0, 80) + "…" : s;
        return t.replaceAll("[^\\x20-\\x7e]", "?");
    }
}
