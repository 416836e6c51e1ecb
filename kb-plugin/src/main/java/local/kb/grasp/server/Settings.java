package local.kb.grasp.server;

/**
 * The one place the server reads its settings from: a system property of the name first (what tests
 * and {@code java -DNAME=value -jar} set), else the environment variable (what {@code npm start},
 * docker-compose and a shell set); blank counts as unset. {@link StoreConfig} and
 * {@link StepImportConfig} turn the values into a checked configuration.
 */
final class Settings {
    private Settings() {}

    /** The value, trimmed, or null when neither a system property nor an environment variable sets it. */
    static String get(String name) {
        String v = System.getProperty(name);
        if (v == null) v = System.getenv(name);
        return v == null || v.isBlank() ? null : v.trim();
    }

    /** A whole number setting, {@code dflt} when unset; anything else is refused with the setting's name. */
    static int integer(String name, int dflt) {
        String v = get(name);
        if (v == null) return dflt;
        try {
            return Integer.parseInt(v);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(name + " must be a number, got '" + v + "'");
        }
    }
}
