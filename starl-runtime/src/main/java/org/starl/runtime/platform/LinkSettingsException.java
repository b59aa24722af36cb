package org.starl.runtime.platform;

/** A platform's complaint about one key of its {@link LinkSettings}. */
public final class LinkSettingsException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    private final String key;

    /** A complaint about {@code key}. */
    public LinkSettingsException(String key, String message) {
        super(message);
        this.key = key;
    }

    /** The key complained about, within the platform's section. */
    public String key() {
        return key;
    }
}
