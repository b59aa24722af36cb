package org.starl.json;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;

/** The one obstacle reader: a trace's rules and a written file's give the same obstacles, and refuse each in their words. */
class ObstacleJsonTest {
    private static final ObjectMapper MAPPER = new ObjectMapper();
    private static final ObstacleJson WRITTEN = ObstacleJson.written(1e9);
    private static final Obstacles EVERY_TYPE = new Obstacles(List.of(
            new BoxObstacle(new ItemPosition(2300, 0, 0), new ItemPosition(2700, 2000, 3000)),
            new PrismObstacle(List.of(new PlanarPoint(0, 0), new PlanarPoint(500, 0), new PlanarPoint(0, 500)),
                    Double.NEGATIVE_INFINITY, 800),
            RoundObstacle.ball(new ItemPosition(1000.25, 1500, 1000), 600),
            RoundObstacle.column(new ItemPosition(4000, 2500.5, 0), 350.125)));

    /** A refusal, as a reader would report it: the key path and the message. */
    static final class Refused extends Exception {
        private static final long serialVersionUID = 1L;

        Refused(String keyPath, String message) {
            super(keyPath + ": " + message);
        }
    }

    private static JsonNode json(String text) throws Exception {
        return MAPPER.readTree(text.replace('\'', '"'));
    }

    @Test
    void bothRulesReadEveryTypeAlike() throws Exception {
        String list = "[{'type':'box','min':[2300,0,0],'max':[2700,2000,3000]},"
                + "{'type':'polygon','points':[[0,0],[500,0],[0,500]],'zmin':null,'zmax':800},"
                + "{'type':'ball','center':[1000.25,1500,1000],'radiusMm':600},"
                + "{'type':'column','center':[4000,2500.5,0],'radiusMm':350.125}]";
        assertThat(ObstacleJson.TRACE.list(json(list), "obstacles", Refused::new)).isEqualTo(EVERY_TYPE);
        assertThat(WRITTEN.list(json(list), "obstacles", Refused::new)).isEqualTo(EVERY_TYPE);
        // A person may leave an unbounded end out; the writer always writes it, as null.
        assertThat(WRITTEN.list(json(list.replace("'zmin':null,", "")), "obstacles", Refused::new))
                .isEqualTo(EVERY_TYPE);
        assertThatThrownBy(() -> ObstacleJson.TRACE.list(json(list.replace("'zmin':null,", "")), "obstacles",
                Refused::new)).hasMessage("obstacles[1]: missing field 'zmin'");
    }

    @Test
    void aTracesObstacleIsRefusedAtItsField() throws Exception {
        assertThatThrownBy(() -> ObstacleJson.TRACE.obstacle(json("{'type':'box','min':[0,0],'max':[1,1,1]}"), "unsafe[0]",
                Refused::new)).hasMessage("unsafe[0].min: must be [x, y, z]");
        assertThatThrownBy(() -> ObstacleJson.TRACE.obstacle(json("{'type':'cylinder'}"), "unsafe[0]", Refused::new))
                .hasMessage("unsafe[0].type: unknown obstacle type 'cylinder'");
        assertThatThrownBy(() -> ObstacleJson.TRACE.obstacle(json("{'type':'ball','center':[0,0,0],'radiusMm':-1}"),
                "unsafe[0]", Refused::new)).hasMessage("unsafe[0]: a malformed ball: the radius of a round obstacle "
                + "must be a finite number >= 0, not -1.0");
    }

    @Test
    void aWrittenObstacleIsCheckedFurther() throws Exception {
        assertThatThrownBy(() -> WRITTEN.obstacle(json("{'type':'box','min':[0,0,0],'max':[1,2e9,1]}"), "o",
                Refused::new)).hasMessage("o.max[1]: a coordinate must be a number of millimetres from "
                + "-1,000,000,000 to 1,000,000,000, not 2.0E9");
        assertThatThrownBy(() -> WRITTEN.obstacle(json("{'type':'box','min':[0,0,5],'max':[1,1,1]}"), "o",
                Refused::new)).hasMessage("o.max: must not be below 'min' in any coordinate");
        assertThatThrownBy(() -> WRITTEN.obstacle(json("{'type':'column','center':[0,0,0],'min':[0,0,0]}"), "o",
                Refused::new)).hasMessage("o.min: a column has 'center' and 'radiusMm' only; 'min' is for boxes");
        assertThatThrownBy(() -> WRITTEN.obstacle(json("{'type':'polygon','points':[[0,0],[1,0],[0,1]],'zmin':5,"
                + "'zmax':1}"), "o", Refused::new)).hasMessage("o.zmax: must not be below zmin");
        assertThatThrownBy(() -> WRITTEN.obstacle(json("{'type':'cylinder'}"), "o", Refused::new))
                .hasMessage("o.type: unknown obstacle type 'cylinder'; known types: box, polygon, ball, column");
        assertThatThrownBy(() -> WRITTEN.obstacle(json("null"), "o", Refused::new))
                .hasMessage("o: must be an object, not null");
    }
}
