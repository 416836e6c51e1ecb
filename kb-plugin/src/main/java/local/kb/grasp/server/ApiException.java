package local.kb.grasp.server;

/** An error answered to the client with an HTTP status and a message (never a stack trace). */
final class ApiException extends RuntimeException {
    final int status;
    final int line;
    final int column;
    /**
     * RDF4J's error type ("MALFORMED QUERY", "MALFORMED DATA", "UNSUPPORTED FILE FORMAT", "UNSUPPORTED QUERY
     * LANGUAGE") or null: a plain-text answer starts with it, so RDF4J's client raises the matching exception
     * (MalformedQueryException, RDFParseException, ...) instead of a generic one.
     */
    final String errorType;
    /** Seconds the client should wait before it tries again (the {@code Retry-After} header), or -1. */
    int retryAfterSeconds = -1;

    ApiException(int status, String message) {
        this(status, message, -1, -1);
    }

    ApiException(int status, String message, int line, int column) {
        this(status, null, message, line, column);
    }

    ApiException(int status, String errorType, String message, int line, int column) {
        super(message, null, false, false);
        this.status = status;
        this.errorType = errorType;
        this.line = line;
        this.column = column;
    }

    /** This answer with a {@code Retry-After} of {@code seconds} (a 503 that will pass). */
    ApiException retryAfter(int seconds) {
        this.retryAfterSeconds = seconds;
        return this;
    }

    static ApiException badRequest(String message) { return new ApiException(400, message); }

    static ApiException notFound(String message) { return new ApiException(404, message); }

    static ApiException methodNotAllowed(String method) {
        return new ApiException(405, "method " + method + " is not allowed here");
    }
}
