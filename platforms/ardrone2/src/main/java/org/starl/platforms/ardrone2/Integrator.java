package org.starl.platforms.ardrone2;

/**
 * A fixed-step ODE integrator. Implementations may keep scratch space, so one instance
 * serves one model; {@link #copy()} gives another for a copied model.
 */
public interface Integrator {

    /** Advances {@code y} in place by one step of {@code stepS} seconds. */
    void step(Derivatives f, double[] y, double stepS);

    /** An independent integrator of the same kind. */
    Integrator copy();
}
