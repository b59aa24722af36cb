package org.starl.platforms.irobotcreate;

import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;

class TrackerMeasure {
    @Test
    void measure() {
        for (double latency : new double[] {0.0, 0.02, 0.05}) {
            for (double noiseLevel : new double[] {0.0, 0.05}) {
                RandomSource random = RandomSource.seeded(42);
                double worstEntry = 0, worstRatio = 0, worstAfter = 0, worstFinal = 0, worstSettle = 0, worstArrive=0;
                int left = 0;
                for (int i = 0; i < 200; i++) {
                    double x = random.nextDouble(-2000, 2000), y = random.nextDouble(-2000, 2000);
                    double heading = random.nextDouble(-Math.PI, Math.PI);
                    double angle = random.nextDouble(-Math.PI, Math.PI), dist = random.nextDouble(0, 4000);
                    ItemPosition wp = ItemPosition.of(x + dist * Math.cos(angle), y + dist * Math.sin(angle));
                    CreateModel model = new CreateModel(CreateModel.Settings.CREATE_1.withLatency(latency).withNoise(noiseLevel),
                            Pose.of(x, y, 0, heading));
                    TrackerLoop loop = new TrackerLoop(model, CreateTracker.Gains.DEFAULT, IRobotCreate.PARAMETERS, wp,
                            random.split(), random.nextInt(50) * 1000L);
                    loop.runFor(30);
                    double entry = loop.firstInsideMicros / 1e6;
                    worstEntry = Math.max(worstEntry, entry);
                    worstRatio = Math.max(worstRatio, (entry - 2) / Math.max(dist, 1) * 1000);
                    worstAfter = Math.max(worstAfter, loop.worstDistanceAfterEnteringMm);
                    worstFinal = Math.max(worstFinal, loop.distanceMm());
                    if (loop.leftAfterEntering) left++;
                    worstSettle = Math.max(worstSettle, (loop.lastMovingMicros - loop.firstInsideMicros) / 1e6);
                    worstArrive = Math.max(worstArrive, (loop.lastMovingMicros/1e6 - 2) / Math.max(dist, 1) * 1000);
                    if (loop.firstInsideMicros < 0) System.out.println("never " + i + " dist " + dist + " final " + loop.distanceMm());
                }
                System.out.printf("latency %.2f noise %.2f: worst entry %.2f s, worst (entry-2)/km %.2f, worst after entering %.1f mm, final %.1f, left %d settle %.2f arrive-2/km %.2f%n",
                        latency, noiseLevel, worstEntry, worstRatio, worstAfter, worstFinal, left, worstSettle, worstArrive);
            }
        }
    }
}
