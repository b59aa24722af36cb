package org.starl.runtime.coord;

/**
 * Settings of the coordination services.
 *
 * @param heartbeatPeriodMicros how often a robot broadcasts a heartbeat (and its barrier state)
 * @param suspectTimeoutMicros  a peer not heard from for longer than this is suspected
 * @param lockRetryMicros       how often an unanswered lock request or grant is sent again
 * @param leaseMicros           how long a grant lasts, measured from the request it answers; a
 *                              new lock manager also waits this long before its first grant
 */
public record CoordConfig(long heartbeatPeriodMicros, long suspectTimeoutMicros, long lockRetryMicros,
                          long leaseMicros) {

    /** 100 ms heartbeats, suspicion after 1 s of silence, 100 ms retries, 2 s leases. */
    public static final CoordConfig DEFAULT = new CoordConfig(100_000, 1_000_000, 100_000, 2_000_000);

    /** Checks the ranges. */
    public CoordConfig {
        if (heartbeatPeriodMicros <= 0 || lockRetryMicros <= 0) {
            throw new IllegalArgumentException("periods must be positive");
        }
        if (suspectTimeoutMicros <= heartbeatPeriodMicros) {
            throw new IllegalArgumentException("suspectTimeoutMicros must exceed heartbeatPeriodMicros");
        }
        if (leaseMicros <= lockRetryMicros) {
            throw new IllegalArgumentException("leaseMicros must exceed lockRetryMicros");
        }
    }
}
