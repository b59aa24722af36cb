package org.starl.sim.plot;

import java.util.List;
import org.jfree.data.xy.AbstractXYDataset;
import org.jfree.data.xy.XYSeries;

/**
 * Series made complete before they are drawn, as one dataset. JFreeChart's own collection checks
 * each series it is given against all it has, which thousands of robots' series make quadratic;
 * these are distinct by construction and never change.
 */
final class SeriesDataset extends AbstractXYDataset {
    private static final long serialVersionUID = 1L;
    private final List<XYSeries> series;

    SeriesDataset(List<XYSeries> series) {
        this.series = List.copyOf(series);
    }

    @Override
    public int getSeriesCount() {
        return series.size();
    }

    @Override
    public Comparable<?> getSeriesKey(int index) {
        return series.get(index).getKey();
    }

    @Override
    public int getItemCount(int index) {
        return series.get(index).getItemCount();
    }

    @Override
    public Number getX(int index, int item) {
        return series.get(index).getX(item);
    }

    @Override
    public Number getY(int index, int item) {
        return series.get(index).getY(item);
    }

    /** The smallest and largest x ({@code x} true) or y of all series, or {NaN, NaN} if they are empty. */
    double[] bounds(boolean x) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (XYSeries each : series) {
            if (!each.isEmpty()) {
                lo = Math.min(lo, x ? each.getMinX() : each.getMinY());
                hi = Math.max(hi, x ? each.getMaxX() : each.getMaxY());
            }
        }
        return hi >= lo ? new double[] {lo, hi} : new double[] {Double.NaN, Double.NaN};
    }
}
