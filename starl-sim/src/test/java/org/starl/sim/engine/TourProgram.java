package org.starl.sim.engine;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.dsm.SwVariable;
import org.starl.runtime.dsm.ValueType;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.Block;
import org.starl.runtime.program.StarlProgram;

/**
 * A hand-written program in the shape the compiler emits: visit the scenario's way-points in
 * order, retrying a leg that fails or gives up, and count the legs in a sharedsw slot.
 */
public final class TourProgram extends StarlProgram {
    private enum Loc { INIT, GO, WAIT, FINISHED }

    private Loc loc = Loc.INIT;
    private List<ItemPosition> route = new ArrayList<>();
    private long leg;
    private final SwVariable<Long> legs;

    public TourProgram(AppContext ctx) {
        super(ctx);
        legs = ctx.shared().singleWriter("legs", ValueType.INT, 0L);
    }

    @Override
    public String name() {
        return "tour";
    }

    @Override
    public List<Block> blocks() {
        return List.of(
                Block.of("initialize", () -> loc == Loc.INIT, () -> {
                    route = new ArrayList<>(ctx.getInput());
                    leg = 0;
                    loc = route.isEmpty() ? Loc.FINISHED : Loc.GO;
                }),
                Block.of("go", () -> loc == Loc.GO, () -> {
                    ctx.doReachAvoid(route.get((int) leg), ctx.getObstacles());
                    loc = Loc.WAIT;
                }),
                Block.of("arrived", () -> loc == Loc.WAIT && ctx.done(), () -> {
                    leg++;
                    legs.set(ctx.getId(), leg);
                    ctx.log("leg " + leg + " done at " + ctx.getTime());
                    loc = leg < route.size() ? Loc.GO : Loc.FINISHED;
                }),
                Block.of("retry", () -> loc == Loc.WAIT && (ctx.failed() || !ctx.active() && !ctx.done()),
                        () -> loc = Loc.GO));
    }
}
