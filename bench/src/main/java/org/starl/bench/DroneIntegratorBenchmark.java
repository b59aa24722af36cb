package org.starl.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.starl.platforms.ardrone2.Airframe;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.DroneModel;
import org.starl.platforms.ardrone2.Integrator;
import org.starl.platforms.ardrone2.Rk4Integrator;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.random.RandomSource;

/**
 * One simulated second of 10,000 AR.Drone models flying in wind at the simulator's 10 ms
 * physics step, integrated by the model's hand-rolled RK4 and by Commons Math's classical
 * Runge–Kutta integrator ({@code integrate} and {@code singleStep}). The three must agree;
 * the figure that matters is the wall time per simulated second.
 */
public final class DroneIntegratorBenchmark implements Benchmark {
    static final int DRONES = 10_000;
    static final double PHYSICS_STEP_S = 0.01;
    static final int STEPS_PER_SECOND = 100;
    private static final int ROUNDS = 10;
    private static final int WARM_UP_ROUNDS = 2;

    @Override
    public String name() {
        return "drone-integrator";
    }

    @Override
    public String description() {
        return "AR.Drone model, 10,000 drones x 1 simulated s at 10 ms steps: hand-rolled RK4 vs Commons Math";
    }

    @Override
    public List<Figure> run() {
        List<Supplier<Integrator>> kinds = new ArrayList<>();
        kinds.add(() -> new Rk4Integrator(DroneModel.DIMENSION));
        kinds.add(() -> new CommonsMathRk4(false));
        kinds.add(() -> new CommonsMathRk4(true));
        double[] best = bestInterleaved(kinds);
        double handRolled = best[0];
        double integrate = best[1];
        double singleStep = best[2];
        double disagreement = Math.max(disagreement(new CommonsMathRk4(false)), disagreement(new CommonsMathRk4(true)));
        if (disagreement > 1e-6) {
            throw new IllegalStateException("the integrators disagree by " + disagreement + " mm");
        }
        List<Figure> figures = new ArrayList<>();
        figures.add(new Figure("hand-rolled RK4, 10,000 drones x 1 simulated s", handRolled * 1e3, "ms"));
        figures.add(new Figure("Commons Math ClassicalRungeKuttaIntegrator.integrate, same", integrate * 1e3, "ms"));
        figures.add(new Figure("Commons Math ClassicalRungeKuttaIntegrator.singleStep, same", singleStep * 1e3, "ms"));
        figures.add(new Figure("hand-rolled RK4 per drone-step", handRolled / (DRONES * STEPS_PER_SECOND) * 1e9, "ns"));
        figures.add(new Figure("Commons Math integrate / hand-rolled", integrate / handRolled, "x"));
        figures.add(new Figure("Commons Math singleStep / hand-rolled", singleStep / handRolled, "x"));
        figures.add(new Figure("largest disagreement after 1 s", disagreement, "mm"));
        return figures;
    }

    /**
     * The best of several rounds for each kind, seconds of wall time for one simulated second
     * of the fleet; the kinds take turns within each round, so that a busy machine slows all alike.
     */
    private static double[] bestInterleaved(List<Supplier<Integrator>> kinds) {
        double[] best = new double[kinds.size()];
        java.util.Arrays.fill(best, Double.MAX_VALUE);
        for (int round = 0; round < WARM_UP_ROUNDS + ROUNDS; round++) {
            for (int kind = 0; kind < kinds.size(); kind++) {
                Fleet fleet = new Fleet(kinds.get(kind));
                Stopwatch stopwatch = Stopwatch.start();
                fleet.fly(STEPS_PER_SECOND);
                double seconds = stopwatch.elapsedSeconds();
                if (round >= WARM_UP_ROUNDS) {
                    best[kind] = Math.min(best[kind], seconds);
                }
            }
        }
        return best;
    }

    /** Largest position difference between {@code other} and the hand-rolled RK4 after one second, mm. */
    private static double disagreement(Integrator other) {
        Fleet reference = new Fleet(() -> new Rk4Integrator(DroneModel.DIMENSION), 100);
        Fleet compared = new Fleet(other::copy, 100);
        reference.fly(STEPS_PER_SECOND);
        compared.fly(STEPS_PER_SECOND);
        double worst = 0;
        for (int i = 0; i < reference.drones.size(); i++) {
            worst = Math.max(worst, reference.drones.get(i).pose().position()
                    .distance(compared.drones.get(i).pose().position()));
        }
        return worst;
    }

    /** Drones in flight, each with its own commands and wind. */
    private static final class Fleet {
        final List<DroneModel> drones = new ArrayList<>();
        final List<Disturbance> winds = new ArrayList<>();
        final RandomSource noise = RandomSource.seeded(0);

        Fleet(Supplier<Integrator> integrators) {
            this(integrators, DRONES);
        }

        Fleet(Supplier<Integrator> integrators, int count) {
            RandomSource random = RandomSource.seeded(2024);
            for (int i = 0; i < count; i++) {
                DroneModel drone = new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR,
                        Pose.of(random.nextDouble(0, 5000), random.nextDouble(0, 3000), random.nextDouble(500, 2500),
                                random.nextDouble(-3, 3)), integrators.get());
                drone.setPitch(random.nextDouble(-0.2, 0.2));
                drone.setRoll(random.nextDouble(-0.2, 0.2));
                drone.setGaz(random.nextDouble(-300, 300));
                drone.setYawSpeed(random.nextDouble(-1, 1));
                drones.add(drone);
                winds.add(new Disturbance(random.nextDouble(-1500, 1500), random.nextDouble(-1500, 1500), 0));
            }
        }

        void fly(int steps) {
            for (int step = 0; step < steps; step++) {
                for (int i = 0; i < drones.size(); i++) {
                    drones.get(i).step(PHYSICS_STEP_S, winds.get(i), noise);
                }
            }
        }
    }
}
