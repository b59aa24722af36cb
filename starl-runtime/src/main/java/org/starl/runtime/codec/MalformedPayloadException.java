package org.starl.runtime.codec;

/** A payload whose bytes do not decode: truncated, over-long, or of a shape no sender writes. */
public final class MalformedPayloadException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /** An exception saying what was wrong with the bytes. */
    public MalformedPayloadException(String message) {
        super(message);
    }
}
