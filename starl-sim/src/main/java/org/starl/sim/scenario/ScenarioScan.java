package org.starl.sim.scenario;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.exc.StreamConstraintsException;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;
import org.starl.json.JsonKeyPath;
import org.starl.json.JsonReadLimits;
import org.starl.json.JsonSyntax;

/**
 * The first read of a scenario, streaming: its syntax, the reader's limits (nesting, string,
 * number and key lengths), the length of every array, the number of values, and numbers too
 * large to be finite. It keeps nothing, so a file beyond a limit is refused, where it goes
 * beyond it, before anything of its size is built.
 */
final class ScenarioScan {
    private ScenarioScan() {
    }

    /** Refuses {@code json} (the text of {@code file}) at its first fault; {@code factory} enforces the reader's limits. */
    static void check(Path file, String json, JsonFactory factory) throws ScenarioException {
        JsonKeyPath path = new JsonKeyPath();
        JsonParser parser = null;
        try (JsonParser p = factory.createParser(json)) {
            parser = p;
            long values = 0;
            JsonToken token;
            while ((token = p.nextToken()) != null) {
                if (!path.advance(token, p)) {
                    continue;
                }
                if (++values > ScenarioLimits.MAX_VALUES) {
                    throw at(file, p.currentTokenLocation(), path.toString(), String.format(Locale.ROOT,
                            "more than %1$,d values (numbers, strings, booleans, nulls, arrays and objects); a scenario "
                                    + "holds at most %1$,d", ScenarioLimits.MAX_VALUES));
                }
                int index = path.index();
                if (index >= ScenarioLimits.SMALLEST_CAP) {
                    ScenarioLimits.Cap cap = ScenarioLimits.capOf(path.enclosingPattern());
                    if (index >= cap.max()) {
                        String element = path.toString();
                        throw at(file, p.currentTokenLocation(), element.substring(0, element.lastIndexOf('[')),
                                String.format(Locale.ROOT, "more than %1$,d %2$s; a scenario has at most %1$,d",
                                        cap.max(), cap.what()));
                    }
                }
                if (token == JsonToken.VALUE_STRING && p.getTextLength() > ScenarioLimits.MAX_STRING_CHARS) {
                    throw at(file, p.currentTokenLocation(), path.toString(),
                            ScenarioLimits.READ_LIMITS.stringTooLong());
                }
                if (token == JsonToken.VALUE_NUMBER_FLOAT && !Double.isFinite(p.getDoubleValue())) {
                    // 1e400 reads as infinity: no quantity of a scenario is infinite.
                    throw at(file, p.currentTokenLocation(), path.toString(),
                            "a number too large to be finite; every number of a scenario is finite");
                }
            }
        } catch (StreamConstraintsException e) {
            if (parser == null) {
                throw new ScenarioException(file, 0, 0, "", "the file is beyond the limits of the JSON reader");
            }
            JsonReadLimits.Violation violation = ScenarioLimits.READ_LIMITS.describe(e, parser);
            throw at(file, violation.location(), violation.keyPath(), violation.message());
        } catch (JsonProcessingException e) {
            throw at(file, e.getLocation(), "", "invalid JSON: " + JsonSyntax.describe(e, json, "file"));
        } catch (IOException e) {
            throw new ScenarioException(file, 0, 0, "", "cannot read the file: " + e.getMessage());
        }
    }

    private static ScenarioException at(Path file, JsonLocation location, String keyPath, String message) {
        return new ScenarioException(file, location == null ? 0 : location.getLineNr(),
                location == null ? 0 : location.getColumnNr(), keyPath, message);
    }
}
