package local.kb.grasp.server;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.sun.net.httpserver.HttpExchange;

import java.io.IOException;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;

/**
 * {@code POST /import/step}: a STEP file (AP203/AP214/AP242) as the request body, answered with
 * its parts as OntoBREP Turtle ({@code text/turtle}); nothing is stored. The client then
 * uploads that RDF the usual way (a REST transaction: ADD, check, COMMIT; sparql/parts/).
 * A client that asks for {@code Accept: application/x-binary-rdf} gets the same statements in
 * RDF4J's binary RDF format instead, which a store reads ~7× faster than Turtle (the GUI does).
 *
 * <p>Query parameters: {@code name} (the part's label; an assembly's, with one part per solid),
 * {@code file} (the uploaded file's name: the label of parts whose STEP product name names
 * nothing, such as "(Unsaved)" or a translator's name), {@code deflection} (mesh deflection as a fraction of each part's size, default 0.001),
 * {@code angularDeflection} (radians, default 0.1) and {@code progress} (a random id the client
 * names this conversion with, to follow it on {@code GET /import/step/progress?id=<id>},
 * {@link #progress}). Answer headers: {@code X-Import-Warnings}
 * (a JSON array of sentences, ASCII, e.g. faces OpenCascade could not triangulate),
 * {@code X-Import-Report} (the same, for what the conversion did: faces on one surface joined,
 * free-form surfaces recognised),
 * {@code X-Import-Namespace} (the namespace of every IRI the file got: the same file always
 * gets the same one), {@code X-Import-Parts} (how many parts), {@code X-Import-Seconds} (the
 * conversion's own time in the worker) and {@code Server-Timing} (its phases: read, mesh, write). Limits: the server's body limit
 * (413) and time limit (503, the converter is stopped); a file the converter refuses is a 400.
 */
final class StepImportHandler implements AutoCloseable {
    static final String PATH = "/import/step";
    static final String PROGRESS_PATH = PATH + "/progress";
    static final Set<String> MEDIA_TYPES = Set.of("model/step", "application/step", "application/octet-stream");
    /** Turtle first: the default, for people and the command line; binary RDF when the client asks for it. */
    private static final List<ContentNegotiation.Offer<String>> FORMATS = List.of(
            new ContentNegotiation.Offer<>(List.of("text/turtle"), "turtle"),
            new ContentNegotiation.Offer<>(List.of("application/x-binary-rdf"), "binary"));
    private static final ObjectMapper ASCII_JSON = new ObjectMapper().configure(JsonGenerator.Feature.ESCAPE_NON_ASCII, true);

    private final StoreConfig config;
    private final StepImportConfig stepConfig;
    private final StepWorker worker;
    private final ConversionProgress progress = new ConversionProgress();

    StepImportHandler(StoreConfig config, StepImportConfig stepConfig) {
        this.config = config;
        this.stepConfig = stepConfig;
        this.worker = new StepWorker(stepConfig);
        if (stepConfig.mode() == StepImportConfig.Mode.ON) worker.startInBackground();
    }

    void handle(HttpExchange ex) throws IOException {
        if (!ex.getRequestMethod().equals("POST")) throw ApiException.methodNotAllowed(ex.getRequestMethod());
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(config.queryTimeoutSeconds());
        if (stepConfig.mode() == StepImportConfig.Mode.OFF) {
            throw new ApiException(503, "the STEP import is switched off on this server (STEP_IMPORT=off)");
        }
        Params params = new Params(Exchanges.queryParams(ex));
        String id = params.first("progress");
        // named before the body is read: a client polling while its file still arrives sees it arrive
        ConversionProgress.Tracker tracker = id == null ? null : progress.start(ConversionProgress.checkId("progress", id));
        try {
            convert(ex, params, deadline, tracker == null ? ConversionProgress.Listener.NONE : tracker);
            if (tracker != null) tracker.finished(true);
        } catch (IOException | RuntimeException e) {
            if (tracker != null) tracker.finished(false);
            throw e;
        }
    }

    private void convert(HttpExchange ex, Params params, long deadline, ConversionProgress.Listener listener) throws IOException {
        byte[] step = Exchanges.readBody(ex, config.maxBodyBytes()); // read first: the client then sees the answer
        String type = Exchanges.mediaType(ex);
        if (!MEDIA_TYPES.contains(type)) {
            throw new ApiException(415, "send the STEP file as the request body with Content-Type model/step, "
                    + "application/step or application/octet-stream" + (type.isEmpty() ? "" : " (not " + type + ")"));
        }
        if (step.length == 0) throw ApiException.badRequest("the STEP file is empty (0 bytes): nothing to convert (the file goes as the request body)");
        ObjectNode options = JsonNodeFactory.instance.objectNode();
        String name = params.first("name");
        if (name != null && !name.isBlank()) options.put("name", name.trim());
        // the uploaded file's name: what parts are labelled after when the file names them with nothing
        String file = params.first("file");
        if (file != null && !file.isBlank()) options.put("fileName", file.trim());
        putNumber(options, params, "deflection", "relativeDeflection");
        putNumber(options, params, "angularDeflection", "angularDeflection");
        // a client that accepts neither (e.g. only JSON, for errors) gets Turtle, as before there was a choice
        String accept = ex.getRequestHeaders().getFirst("Accept");
        options.put("format", ContentNegotiation.choose(accept, FORMATS).orElse(FORMATS.get(0)).value());
        StepWorker.Conversion result = worker.convert(step, options, deadline, config.queryTimeoutSeconds(), listener);
        var headers = ex.getResponseHeaders();
        headers.set("X-Import-Warnings", ASCII_JSON.writeValueAsString(result.warnings()));
        headers.set("X-Import-Report", ASCII_JSON.writeValueAsString(result.report()));
        headers.set("X-Import-Namespace", result.namespace());
        headers.set("X-Import-Parts", Integer.toString(result.parts()));
        headers.set("X-Import-Seconds", String.format(java.util.Locale.ROOT, "%.3f", result.seconds()));
        // the conversion's phases, in the standard header browsers' developer tools show
        headers.set("Server-Timing", result.timings().entrySet().stream()
                .map(e -> String.format(java.util.Locale.ROOT, "%s;dur=%.0f", e.getKey(), e.getValue() * 1000))
                .collect(java.util.stream.Collectors.joining(", ")));
        headers.set("Access-Control-Expose-Headers", "X-Import-Warnings, X-Import-Report, X-Import-Namespace, X-Import-Parts, X-Import-Seconds, Server-Timing");
        headers.set("Vary", "Accept");
        String answerType = result.mediaType().equals("text/turtle") ? "text/turtle; charset=UTF-8" : result.mediaType();
        Exchanges.send(ex, 200, answerType, result.document());
    }

    /**
     * {@code GET /import/step/progress?id=<id>}: how far the conversion named {@code id} is
     * ({@link ConversionProgress}), as JSON. An id the server holds nothing under (its POST has not
     * arrived yet, or it was forgotten) is {@code {"stage": "waiting", "queued": false}}: the GUI's
     * first poll may overtake its own POST, and a 404 there would show as a failed request.
     */
    void progress(HttpExchange ex) throws IOException {
        String method = ex.getRequestMethod();
        if (!method.equals("GET") && !method.equals("HEAD")) throw ApiException.methodNotAllowed(method);
        String id = ConversionProgress.checkId("id", new Params(Exchanges.queryParams(ex)).first("id"));
        ObjectNode json = progress.find(id).map(s -> s.toJson(progress.now())).orElseGet(() -> {
            ObjectNode waiting = JsonNodeFactory.instance.objectNode();
            waiting.put("stage", "waiting");
            waiting.put("queued", false);
            return waiting;
        });
        ex.getResponseHeaders().set("Cache-Control", "no-store");
        Exchanges.send(ex, 200, "application/json", ASCII_JSON.writeValueAsBytes(json));
    }

    private static void putNumber(ObjectNode options, Params params, String parameter, String field) {
        String v = params.first(parameter);
        if (v == null || v.isBlank()) return;
        try {
            options.put(field, Double.parseDouble(v.trim()));
        } catch (NumberFormatException e) {
            throw ApiException.badRequest("parameter '" + parameter + "' must be a number, got '" + v + "'");
        }
    }

    /** The worker's process id, -1 when none runs (tests). */
    long workerPid() {
        return worker.pid();
    }

    @Override
    public void close() {
        worker.close();
    }
}
