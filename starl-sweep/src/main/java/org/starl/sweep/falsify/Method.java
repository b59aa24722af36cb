package org.starl.sweep.falsify;

/** How a search picks the points it runs. */
public enum Method {
    /** Covariance matrix adaptation: independent CMA-ES searches side by side, each restarted when it converges. */
    cmaes,
    /** Uniform random points of the box: the baseline. */
    random
}
