package org.starl.bench;

import org.apache.commons.math3.ode.FirstOrderDifferentialEquations;
import org.apache.commons.math3.ode.nonstiff.ClassicalRungeKuttaIntegrator;
import org.starl.platforms.ardrone2.Derivatives;
import org.starl.platforms.ardrone2.Integrator;

/**
 * The drone model's step done by Commons Math's {@link ClassicalRungeKuttaIntegrator}: the
 * alternative the model's hand-rolled RK4 is measured against. Either through the general
 * {@code integrate} (step handlers, sanity checks, a state wrapper per call) or through
 * {@code singleStep}, the lean entry point Commons Math 3.6 offers for inner loops.
 */
final class CommonsMathRk4 implements Integrator {
    private final boolean singleStep;
    private final Adapter ode = new Adapter();
    private ClassicalRungeKuttaIntegrator integrator;
    private double integratorStepS = Double.NaN;

    CommonsMathRk4(boolean singleStep) {
        this.singleStep = singleStep;
    }

    @Override
    public void step(Derivatives f, double[] y, double stepS) {
        ode.f = f;
        if (stepS != integratorStepS) {
            integrator = new ClassicalRungeKuttaIntegrator(stepS);
            integratorStepS = stepS;
        }
        if (singleStep) {
            double[] next = integrator.singleStep(ode, 0, y, stepS);
            System.arraycopy(next, 0, y, 0, y.length);
        } else {
            integrator.integrate(ode, 0, y, stepS, y);
        }
    }

    @Override
    public Integrator copy() {
        return new CommonsMathRk4(singleStep);
    }

    private static final class Adapter implements FirstOrderDifferentialEquations {
        Derivatives f;

        @Override
        public int getDimension() {
            return f.dimension();
        }

        @Override
        public void computeDerivatives(double t, double[] y, double[] yDot) {
            f.compute(y, yDot);
        }
    }
}
