package org.starl.platforms.ardrone2;

/** A system of first-order ODEs {@code y' = f(y)} whose inputs are held constant over a step. */
public interface Derivatives {

    /** The length of the state vector. */
    int dimension();

    /** Writes {@code f(y)} into {@code yDot}; must not modify {@code y}. */
    void compute(double[] y, double[] yDot);
}
