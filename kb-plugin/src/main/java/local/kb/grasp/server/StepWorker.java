package local.kb.grasp.server;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;

import java.io.BufferedInputStream;
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.ReentrantLock;
import java.util.logging.Logger;

/**
 * The STEP converter kept warm: one Python process ({@code python -m step_import.worker} in the
 * step-import folder) that has OpenCascade loaded and converts one file at a time over its
 * standard input and output (protocol in step_import/worker.py). Loading OpenCascade takes
 * seconds; a warm worker answers a small file in a fraction of one.
 *
 * <p>Every conversion runs under a deadline. A worker that misses it is killed (it may be
 * stuck in OpenCascade, where nothing can interrupt it) and one that dies is noticed by the end
 * of its output; either way a fresh worker is started in the background for the next file and
 * the caller gets a readable {@link ApiException}. The server itself never waits past the
 * deadline.
 */
final class StepWorker implements AutoCloseable {
    private static final Logger LOG = Logger.getLogger(StepWorker.class.getName());
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final int STDERR_LINES = 40;
    private static final int MAX_HEADER_BYTES = 1 << 20;
    private static final long START_SECONDS = 120;

    /** A finished conversion: the document (Turtle or binary RDF, {@code mediaType}) and what the worker says about it. */
    record Conversion(byte[] document, String mediaType, List<String> warnings, List<String> report, String namespace, int parts,
                      double seconds, Map<String, Double> timings) {}

    private final StepImportConfig config;
    private final ReentrantLock lock = new ReentrantLock(true);
    /** The one converter's room: files beyond STEP_QUEUE waiting are refused at once, with Retry-After. */
    private final WorkSlots slots;
    private final ExecutorService io;
    private volatile Process process;
    private InputStream fromWorker;
    private OutputStream toWorker;
    private final Deque<String> stderr = new ArrayDeque<>();
    private volatile boolean closed;

    StepWorker(StepImportConfig config) {
        this.config = config;
        this.slots = new WorkSlots("STEP files", "STEP_QUEUE sets how many wait", 1, config.queue());
        AtomicInteger n = new AtomicInteger();
        this.io = Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, "kb-step-worker-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
    }

    /** Starts (or restarts) the worker without waiting for it, e.g. at server start-up. */
    void startInBackground() {
        io.submit(() -> {
            lock.lock();
            try {
                if (!closed) ensureReady(System.nanoTime() + TimeUnit.SECONDS.toNanos(START_SECONDS));
            } catch (ApiException e) {
                LOG.warning("STEP import: " + e.getMessage());
            } finally {
                lock.unlock();
            }
        });
    }

    /**
     * Converts one STEP file. {@code options} are the request's extra fields (name, deflections);
     * {@code progress} hears the file wait, the worker start and the worker's stages. Throws
     * ApiException: 400 for a file the converter refuses, 503 when the deadline passes or the
     * converter cannot run, 500 when it fails or dies.
     */
    Conversion convert(byte[] step, ObjectNode options, long deadlineNanos, int limitSeconds, ConversionProgress.Listener progress) {
        int waitSeconds = (int) Math.max(0, TimeUnit.NANOSECONDS.toSeconds(deadlineNanos - System.nanoTime()));
        try {
            return slots.run(waitSeconds, progress::queued, () -> convertInTurn(step, options, deadlineNanos, limitSeconds, progress));
        } catch (IOException e) {
            throw new ApiException(500, "cannot talk to the STEP converter: " + e.getMessage());
        }
    }

    /** The conversion once it is this file's turn (its place among the slots taken). */
    private Conversion convertInTurn(byte[] step, ObjectNode options, long deadlineNanos, int limitSeconds,
            ConversionProgress.Listener progress) {
        boolean locked;
        try {
            // only a worker start in the background holds the lock besides the file whose turn it is
            locked = lock.tryLock(Math.max(0, deadlineNanos - System.nanoTime()), TimeUnit.NANOSECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new ApiException(503, "interrupted while waiting for the STEP converter");
        }
        if (!locked) {
            throw new ApiException(503, "the STEP converter did not get free within the time limit of "
                    + limitSeconds + " s; try again later");
        }
        try {
            // a worker that has to start first (the first file, or after a failure) gets its start-up
            // time on top: the limit is for converting the file, not for loading OpenCascade
            if (pid() < 0) progress.starting();
            if (ensureReady(Math.max(deadlineNanos, System.nanoTime() + TimeUnit.SECONDS.toNanos(START_SECONDS)))) {
                deadlineNanos = System.nanoTime() + TimeUnit.SECONDS.toNanos(limitSeconds);
            }
            ObjectNode request = options.deepCopy();
            request.put("length", step.length);
            if (progress != ConversionProgress.Listener.NONE) request.put("progress", true);
            byte[] header = (JSON.writeValueAsString(request) + "\n").getBytes(StandardCharsets.UTF_8);
            InputStream in = fromWorker;
            OutputStream out = toWorker;
            Future<Answer> answer = io.submit(() -> {
                out.write(header);
                out.write(step);
                out.flush();
                return readAnswer(in, progress);
            });
            Answer a;
            try {
                a = answer.get(Math.max(0, deadlineNanos - System.nanoTime()), TimeUnit.NANOSECONDS);
            } catch (TimeoutException e) {
                answer.cancel(true);
                kill("it took longer than the time limit");
                startInBackground();
                throw new ApiException(503, "converting the STEP file took longer than the time limit of " + limitSeconds
                        + " s (QUERY_TIMEOUT_SECONDS), so the converter was stopped; nothing was stored");
            } catch (ExecutionException e) {
                String why = died(e.getCause());
                startInBackground();
                throw new ApiException(500, why + "; nothing was stored, and the converter is restarted for the next file");
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                kill("the request was interrupted");
                throw new ApiException(503, "interrupted while converting the STEP file");
            }
            return a.toConversion();
        } catch (IOException e) {
            throw new ApiException(500, "cannot talk to the STEP converter: " + e.getMessage());
        } finally {
            lock.unlock();
        }
    }

    /** The running worker's process id, -1 when none runs (for tests that make it crash). */
    long pid() {
        Process p = process;
        return p != null && p.isAlive() ? p.pid() : -1;
    }

    // ---------------------------------------------------------------- process life (lock held)

    /** Starts the worker unless it runs; true when it had to be started. */
    private boolean ensureReady(long deadlineNanos) {
        if (closed) throw new ApiException(503, "the server is shutting down");
        Process p = process;
        if (p != null && p.isAlive()) return false;
        if (!Files.isRegularFile(config.python())) {
            throw new ApiException(503, "the STEP import is not installed: " + config.python()
                    + " is missing (npm start and npm test create step-import/.venv; see step-import/README.md)");
        }
        long started = System.nanoTime();
        ProcessBuilder pb = new ProcessBuilder(config.python().toString(), "-m", "step_import.worker")
                .directory(config.directory().toFile());
        pb.environment().put("PYTHONDONTWRITEBYTECODE", "1");
        try {
            p = pb.start();
        } catch (IOException e) {
            throw new ApiException(503, "cannot start the STEP converter (" + config.python() + "): " + e.getMessage());
        }
        synchronized (stderr) {
            stderr.clear();
        }
        Process running = p;
        io.submit(() -> drainStderr(running));
        process = p;
        fromWorker = new BufferedInputStream(p.getInputStream(), 1 << 16);
        toWorker = p.getOutputStream();
        InputStream in = fromWorker;
        Future<JsonNode> ready = io.submit(() -> JSON.readTree(readLine(in)));
        try {
            JsonNode hello = ready.get(Math.max(0, deadlineNanos - System.nanoTime()), TimeUnit.NANOSECONDS);
            if (!hello.path("ready").asBoolean(false)) throw new IOException("unexpected first line " + hello);
        } catch (TimeoutException e) {
            ready.cancel(true);
            kill("it did not get ready in time");
            throw new ApiException(503, "the STEP converter did not start within " + START_SECONDS + " s (loading OpenCascade); try again");
        } catch (ExecutionException | IOException e) {
            String why = died(e instanceof ExecutionException ? e.getCause() : e);
            throw new ApiException(503, "the STEP converter could not start: " + why);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            kill("start-up was interrupted");
            throw new ApiException(503, "interrupted while starting the STEP converter");
        }
        LOG.info(String.format("STEP import ready (worker pid %d, started in %.1f s)", p.pid(),
                (System.nanoTime() - started) / 1e9));
        return true;
    }

    /** After the worker's output failed: a sentence on how it ended (exit code, last error lines). */
    private String died(Throwable cause) {
        Process p = process;
        Integer exit = null;
        if (p != null) {
            try {
                if (p.waitFor(2, TimeUnit.SECONDS)) exit = p.exitValue();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        kill("its output ended");
        StringBuilder sb = new StringBuilder("the STEP converter stopped unexpectedly");
        if (exit != null) sb.append(" (exit code ").append(exit).append(exit == 137 || exit == -9 ? ", killed" : "").append(")");
        else if (cause != null && !(cause instanceof EOFException)) sb.append(" (").append(cause.getMessage()).append(")");
        String tail = stderrTail(3);
        if (!tail.isEmpty()) sb.append(": ").append(tail);
        return sb.toString();
    }

    private void kill(String why) {
        Process p = process;
        process = null;
        if (p == null) return;
        if (p.isAlive() && !closed) LOG.warning("stopping the STEP converter (pid " + p.pid() + "): " + why);
        p.descendants().forEach(ProcessHandle::destroyForcibly);
        p.destroyForcibly();
        try {
            p.waitFor(5, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void drainStderr(Process p) {
        try (var reader = new java.io.BufferedReader(new java.io.InputStreamReader(p.getErrorStream(), StandardCharsets.UTF_8))) {
            String line;
            while ((line = reader.readLine()) != null) {
                LOG.fine("step-import worker: " + line);
                synchronized (stderr) {
                    stderr.addLast(line);
                    while (stderr.size() > STDERR_LINES) stderr.removeFirst();
                }
            }
        } catch (IOException ignored) {
            // the process ended
        }
    }

    private String stderrTail(int lines) {
        List<String> last = new ArrayList<>();
        synchronized (stderr) {
            for (var it = stderr.descendingIterator(); it.hasNext() && last.size() < lines; ) {
                String l = it.next().trim();
                if (!l.isEmpty()) last.add(0, l);
            }
        }
        return String.join(" / ", last);
    }

    // ---------------------------------------------------------------- protocol

    private record Answer(JsonNode header, byte[] body) {
        Conversion toConversion() {
            if (!header.path("ok").asBoolean(false)) {
                String error = header.path("error").asText("the converter gave no reason");
                if ("input".equals(header.path("kind").asText())) throw new ApiException(400, error);
                throw new ApiException(500, "the STEP converter failed on this file: " + error);
            }
            List<String> warnings = new ArrayList<>();
            header.path("warnings").forEach(w -> warnings.add(w.asText()));
            List<String> report = new ArrayList<>();
            header.path("report").forEach(r -> report.add(r.asText()));
            Map<String, Double> timings = new LinkedHashMap<>();
            header.path("timings").fields().forEachRemaining(e -> timings.put(e.getKey(), e.getValue().asDouble()));
            return new Conversion(body, header.path("mediaType").asText("text/turtle"), warnings, report,
                    header.path("namespace").asText(""), header.path("parts").size(), header.path("seconds").asDouble(), timings);
        }
    }

    /** The worker's answer, after the progress lines it sends first when asked to (told to {@code progress}). */
    private static Answer readAnswer(InputStream in, ConversionProgress.Listener progress) throws IOException {
        JsonNode header = JSON.readTree(readLine(in));
        while (header.has("progress")) {
            progress.converting(header.get("progress"));
            header = JSON.readTree(readLine(in));
        }
        if (!header.path("ok").asBoolean(false)) return new Answer(header, new byte[0]);
        long length = header.path("length").asLong(-1);
        if (length < 0 || length > Integer.MAX_VALUE - 16) {
            throw new IOException("the converted part is too large to send (" + length + " bytes)");
        }
        byte[] body = in.readNBytes((int) length);
        if (body.length != length) throw new EOFException("the converter's output ended in the middle of its answer");
        return new Answer(header, body);
    }

    private static byte[] readLine(InputStream in) throws IOException {
        ByteArrayOutputStream line = new ByteArrayOutputStream(256);
        int b;
        while ((b = in.read()) != '\n') {
            if (b < 0) throw new EOFException("the converter's output ended");
            if (line.size() >= MAX_HEADER_BYTES) throw new IOException("the converter's answer line is too long");
            line.write(b);
        }
        return line.toByteArray();
    }

    @Override
    public void close() {
        closed = true;
        kill("the server stops");
        io.shutdownNow();
    }
}
