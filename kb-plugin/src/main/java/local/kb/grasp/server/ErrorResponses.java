package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.query.MalformedQueryException;
import org.eclipse.rdf4j.query.QueryEvaluationException;
import org.eclipse.rdf4j.query.QueryInterruptedException;
import org.eclipse.rdf4j.query.UpdateExecutionException;
import org.eclipse.rdf4j.query.algebra.evaluation.ValueExprEvaluationException;
import org.eclipse.rdf4j.repository.RepositoryException;
import org.eclipse.rdf4j.rio.RDFParseException;
import org.eclipse.rdf4j.rio.UnsupportedRDFormatException;
import org.eclipse.rdf4j.sail.SailException;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.logging.Level;
import java.util.logging.Logger;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Turns exceptions into client answers: JSON {@code {"error": "...", "line": L, "column": C}} when the
 * client's Accept mentions JSON, plain text {@code "... (line L, column C)"} otherwise; the position is in the
 * answer once (the GUI adds the JSON fields to the message). No Java exception text reaches a client: class
 * names and stack traces go to the server log only.
 */
final class ErrorResponses {
    private static final Logger LOG = Logger.getLogger(ErrorResponses.class.getName());
    private static final Pattern LINE_COLUMN = Pattern.compile("line (\\d+), column (\\d+)");
    /** Positions as the parsers write them into messages: " [line 4, column 2]", " at line 3, column 1". */
    private static final Pattern POSITION_TEXT = Pattern.compile(
            "\\s*\\[line -?\\d+(?:, column -?\\d+)?]|\\s+at line \\d+, column \\d+|\\s*\\(line \\d+(?:, column \\d+)?\\)");
    /** A Java exception class name, qualified or not, as in "java.lang.NumberFormatException: ...". */
    private static final Pattern JAVA_EXCEPTION = Pattern.compile(
            "\\b(?:[a-z_$][\\w$]*\\.)*([A-Z][\\w$]*(?:Exception|Error))\\b(?::\\s*)?");
    /** Lines of a stack trace. */
    private static final Pattern STACK_LINE = Pattern.compile(
            "(?m)^\\s*(?:at [\\w$.<>/]+\\(.*\\)|\\.\\.\\. \\d+ more|Caused by:.*)\\s*$\\n?");
    private static final Pattern NUMBER_INPUT = Pattern.compile("(?:[a-z_$][\\w$]*\\.)*NumberFormatException:\\s*For input string: \"([^\"]*)\"");
    static final String NOTHING_CHANGED = "nothing was changed";
    /** RDF4J's error types (org.eclipse.rdf4j.http.protocol.error.ErrorType), see {@link ApiException#errorType}. */
    static final String MALFORMED_QUERY = "MALFORMED QUERY";
    static final String MALFORMED_DATA = "MALFORMED DATA";
    static final String UNSUPPORTED_FILE_FORMAT = "UNSUPPORTED FILE FORMAT";

    private ErrorResponses() {
    }

    /** Maps any failure of a request to an {@link ApiException} (logging unexpected ones). */
    static ApiException toApi(Throwable t, int timeoutSeconds) {
        if (t instanceof ApiException a) return a;
        if (t instanceof Transactions.CommitFailedException) {
            LOG.log(Level.SEVERE, "commit failed", t);
            return new ApiException(500, "the store could not commit the change (details are in the server log)");
        }
        WellTypedSail.IllTypedLiteralException illTyped = find(t, WellTypedSail.IllTypedLiteralException.class);
        if (illTyped != null) {
            return new ApiException(400, "refused: " + illTyped.getMessage() + "; " + NOTHING_CHANGED);
        }
        if (isTimeout(t)) {
            return new ApiException(503, "query exceeded the time limit of " + timeoutSeconds + " s");
        }
        if (t instanceof MalformedQueryException m) {
            return syntaxError("malformed SPARQL: ", m.getMessage());
        }
        RDFParseException parse = find(t, RDFParseException.class);
        if (parse != null) {
            return new ApiException(400, MALFORMED_DATA, "malformed RDF: " + parse.getMessage(),
                    (int) parse.getLineNumber(), (int) parse.getColumnNumber());
        }
        if (t instanceof UnsupportedRDFormatException u) {
            return new ApiException(415, UNSUPPORTED_FILE_FORMAT, u.getMessage(), -1, -1);
        }
        MalformedQueryException mq = find(t, MalformedQueryException.class);
        if (mq != null) return syntaxError("malformed SPARQL: ", mq.getMessage());
        boolean ioFault = find(t, IOException.class) != null;
        NumberFormatException number = find(t, NumberFormatException.class);
        ValueExprEvaluationException valueError = find(t, ValueExprEvaluationException.class);
        if (!ioFault && (number != null || valueError != null)) {
            // an expression met a value it cannot use (ABS("abc"^^xsd:double)); RDF4J may wrap it in a SailException
            String what = number != null ? "NumberFormatException: " + number.getMessage() : valueError.getMessage();
            String prefix = find(t, UpdateExecutionException.class) != null ? "update failed: " : "query evaluation failed: ";
            return new ApiException(400, prefix + clientText(what, false));
        }
        if (!ioFault && t instanceof UpdateExecutionException) {
            // RDF4J reports semantic update errors (e.g. CREATE of an existing graph) as SailException causes
            return new ApiException(400, "update failed: " + rootMessage(t));
        }
        boolean storeFault = ioFault || find(t, SailException.class) != null
                || (t instanceof RepositoryException && t.getCause() != null);
        if (!storeFault && t instanceof QueryEvaluationException) {
            return new ApiException(400, "query evaluation failed: " + t.getMessage());
        }
        if (clientGone(t)) {
            // the browser navigated away or gave up mid-answer: nothing failed here, and no one reads the answer
            LOG.info("the client closed the connection before its answer was written (" + rootMessage(t) + ")");
        } else {
            LOG.log(Level.SEVERE, "request failed", t);
        }
        return new ApiException(500, "internal server error (details are in the server log)");
    }

    /** Whether {@code t} comes from writing to a connection the client has closed. */
    static boolean clientGone(Throwable t) {
        for (Throwable c = t; c != null; c = c.getCause() == c ? null : c.getCause()) {
            if (c instanceof IOException && c.getMessage() != null
                    && (c.getMessage().contains("Broken pipe") || c.getMessage().startsWith("Connection reset"))) {
                return true;
            }
        }
        return false;
    }

    /**
     * Like {@link #toApi(Throwable, int)} for a failure of an evaluation that started at {@code startNanos}
     * under a limit of {@code timeoutSeconds}: when the limit has passed, the failure is the cancellation
     * (RDF4J's timer closes the iteration from another thread, which sometimes surfaces as "iteration has
     * been closed" rather than as a QueryInterruptedException).
     */
    static ApiException toApi(Throwable t, int timeoutSeconds, long startNanos) {
        long elapsedMillis = (System.nanoTime() - startNanos) / 1_000_000;
        boolean evaluationFailure = t instanceof QueryEvaluationException || t instanceof UpdateExecutionException
                || find(t, java.util.NoSuchElementException.class) != null;
        if (evaluationFailure && elapsedMillis >= timeoutSeconds * 1000L - 20) {
            return new ApiException(503, "query exceeded the time limit of " + timeoutSeconds + " s");
        }
        return toApi(t, timeoutSeconds);
    }

    /**
     * Like {@link #toApi(Throwable, int, long)} for the failure of an update's evaluation (its transaction is
     * rolled back): a 503 says so. Failures of the commit itself are not evaluation failures and never a 503.
     */
    static ApiException forUpdate(Throwable t, int timeoutSeconds, long startNanos) {
        if (t instanceof Transactions.CommitFailedException) return toApi(t, timeoutSeconds);
        ApiException a = toApi(t, timeoutSeconds, startNanos);
        if (a.status != 503) return a;
        return new ApiException(503, "the update exceeded the time limit of " + timeoutSeconds
                + " s and was rolled back: " + NOTHING_CHANGED);
    }

    private static String rootMessage(Throwable t) {
        Throwable c = t;
        while (c.getCause() != null && c.getCause() != c) c = c.getCause();
        String m = c.getMessage();
        return m == null ? c.getClass().getSimpleName() : m.trim();
    }

    private static ApiException syntaxError(String prefix, String message) {
        String msg = message == null ? "syntax error" : message.trim();
        Matcher m = LINE_COLUMN.matcher(msg);
        int line = -1;
        int col = -1;
        if (m.find()) {
            line = Integer.parseInt(m.group(1));
            col = Integer.parseInt(m.group(2));
        }
        return new ApiException(400, MALFORMED_QUERY, prefix + msg, line, col);
    }

    static boolean isTimeout(Throwable t) {
        return find(t, QueryInterruptedException.class) != null;
    }

    private static <E extends Throwable> E find(Throwable t, Class<E> type) {
        for (Throwable c = t; c != null; c = c.getCause() == c ? null : c.getCause()) {
            if (type.isInstance(c)) return type.cast(c);
        }
        return null;
    }

    static void send(HttpExchange ex, ApiException e) {
        // JSON when the client prefers JSON (the GUI); RDF4J's client prefers binary and reads the text form
        send(ex, e, ContentNegotiation.prefersJson(ex.getRequestHeaders().getFirst("Accept")));
    }

    /** The answer to a failure, as JSON when {@code json} (endpoints whose answers are JSON anyway), else as text. */
    static void send(HttpExchange ex, ApiException e, boolean json) {
        try {
            String message = clientText(e.getMessage(), e.line >= 0);
            byte[] body;
            String type;
            if (json) {
                StringBuilder sb = new StringBuilder("{\"error\": ").append(jsonString(message));
                if (e.line >= 0) sb.append(", \"line\": ").append(e.line);
                if (e.column >= 0) sb.append(", \"column\": ").append(e.column);
                if (e.retryAfterSeconds > 0) sb.append(", \"retryAfter\": ").append(e.retryAfterSeconds);
                body = sb.append("}\n").toString().getBytes(StandardCharsets.UTF_8);
                type = "application/json; charset=UTF-8";
            } else {
                String text = (e.errorType != null ? e.errorType + ": " : "") + message;
                if (e.line >= 0) {
                    text += " (line " + e.line + (e.column >= 0 ? ", column " + e.column : "") + ")";
                }
                body = (text + "\n").getBytes(StandardCharsets.UTF_8);
                type = "text/plain; charset=UTF-8";
            }
            if (e.status == 405) ex.getResponseHeaders().set("Allow", "GET, POST, PUT, DELETE, HEAD, OPTIONS");
            if (e.retryAfterSeconds > 0) ex.getResponseHeaders().set("Retry-After", String.valueOf(e.retryAfterSeconds));
            Exchanges.send(ex, e.status, type, body);
        } catch (IOException | RuntimeException io) {
            LOG.log(Level.FINE, "could not send the error response", io);
            ex.close();
        }
    }

    /**
     * A message as a client may read it: without stack-trace lines and Java exception class names
     * ({@code java.lang.NumberFormatException: For input string: "abc"} becomes {@code 'abc' is not a valid
     * number}), and, when the answer carries the position in its own fields, without the position the parsers
     * wrote into the text.
     */
    static String clientText(String message, boolean positionGiven) {
        String m = message == null ? "" : message;
        m = STACK_LINE.matcher(m).replaceAll("");
        m = NUMBER_INPUT.matcher(m).replaceAll(r -> Matcher.quoteReplacement("'" + r.group(1) + "' is not a valid number"));
        m = JAVA_EXCEPTION.matcher(m).replaceAll(r -> r.group(1).equals("NumberFormatException") ? "invalid number: " : "");
        if (positionGiven) m = POSITION_TEXT.matcher(m).replaceAll("");
        m = m.strip();
        if (m.endsWith(":")) m = m.substring(0, m.length() - 1).strip();
        return m.isEmpty() ? "the request failed (details are in the server log)" : m;
    }

    /** The message without the position text the parsers put into it (the position goes into its own fields). */
    static String withoutPosition(String message) {
        return message == null ? "" : POSITION_TEXT.matcher(message).replaceAll("").strip();
    }

    static String jsonString(String s) {
        StringBuilder sb = new StringBuilder("\"");
        for (char c : (s == null ? "" : s).toCharArray()) {
            switch (c) {
                case '"' -> sb.append("\\\"");
                case '\\' -> sb.append("\\\\");
                case '\n' -> sb.append("\\n");
                case '\r' -> sb.append("\\r");
                case '\t' -> sb.append("\\t");
                default -> {
                    if (c < 0x20) sb.append(String.format("\\u%04x", (int) c));
                    else sb.append(c);
                }
            }
        }
        return sb.append('"').toString();
    }
}
