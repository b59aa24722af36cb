package org.starl.runtime.dsm;

/**
 * Counters of one robot's shared memory.
 *
 * @param updatesSent      update messages sent (one effect's writes, or answers to digests)
 * @param digestsSent      digests sent (periodic and echoed)
 * @param entriesApplied   received slot values that were newer and replaced the local copy
 * @param entriesStale     received slot values that were not newer (duplicates, reordering)
 * @param entriesRejected  received entries that broke a rule: wrong type, a sw slot stamped by
 *                         someone other than its owner, a slot out of range
 * @param unknownVariables received entries of a variable this program does not declare
 * @param digestsReceived  digests received
 */
public record DsmStats(long updatesSent, long digestsSent, long entriesApplied, long entriesStale,
                       long entriesRejected, long unknownVariables, long digestsReceived) {
}
