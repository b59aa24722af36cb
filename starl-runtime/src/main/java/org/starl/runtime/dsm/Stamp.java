package org.starl.runtime.dsm;

/**
 * The order of writes to one shared slot. For {@code sharedsw} the {@code major} part is the
 * owner's version and {@code writer} the owner; for {@code sharedmw} it is the hybrid logical
 * timestamp and the writer's id. The higher stamp wins; ties cannot happen between different
 * writes, because a writer never reuses a stamp.
 */
record Stamp(long major, int writer) implements Comparable<Stamp> {

    /** The stamp of an initial value: lower than any write's. */
    static final Stamp INITIAL = new Stamp(0, -1);

    @Override
    public int compareTo(Stamp other) {
        int byMajor = Long.compare(major, other.major);
        return byMajor != 0 ? byMajor : Integer.compare(writer, other.writer);
    }

    boolean isNewerThan(Stamp other) {
        return compareTo(other) > 0;
    }
}
