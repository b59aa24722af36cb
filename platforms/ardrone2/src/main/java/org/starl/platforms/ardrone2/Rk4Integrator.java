package org.starl.platforms.ardrone2;

/**
 * The classical fourth-order Runge–Kutta step, written out over preallocated arrays: no
 * allocation per step. The model's integrator: at 10,000 drones it costs a fraction of
 * Commons Math's {@code ClassicalRungeKuttaIntegrator} (see docs/platforms.md and
 * {@code starl bench drone}).
 */
public final class Rk4Integrator implements Integrator {
    private final int n;
    private final double[] k1;
    private final double[] k2;
    private final double[] k3;
    private final double[] k4;
    private final double[] probe;

    /** An integrator for systems of {@code dimension} equations. */
    public Rk4Integrator(int dimension) {
        this.n = dimension;
        this.k1 = new double[dimension];
        this.k2 = new double[dimension];
        this.k3 = new double[dimension];
        this.k4 = new double[dimension];
        this.probe = new double[dimension];
    }

    @Override
    public void step(Derivatives f, double[] y, double stepS) {
        double half = stepS / 2;
        f.compute(y, k1);
        for (int i = 0; i < n; i++) {
            probe[i] = y[i] + half * k1[i];
        }
        f.compute(probe, k2);
        for (int i = 0; i < n; i++) {
            probe[i] = y[i] + half * k2[i];
        }
        f.compute(probe, k3);
        for (int i = 0; i < n; i++) {
            probe[i] = y[i] + stepS * k3[i];
        }
        f.compute(probe, k4);
        double sixth = stepS / 6;
        for (int i = 0; i < n; i++) {
            y[i] += sixth * (k1[i] + 2 * (k2[i] + k3[i]) + k4[i]);
        }
    }

    @Override
    public Integrator copy() {
        return new Rk4Integrator(n);
    }
}
