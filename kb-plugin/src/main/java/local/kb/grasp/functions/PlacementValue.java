package local.kb.grasp.functions;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.query.algebra.evaluation.function.Function;

import local.kb.grasp.poses.PlacementList;
import local.kb.grasp.vocab.KBF;

/**
 * {@code kbf:placementValue(?placements, "field", ?rank?, ?j?)}: one field of the list made by
 * {@code kbf:restingPlacements} (fields in {@link PlacementList#value}); unbound where it has none.
 */
public final class PlacementValue implements Function {
    @Override
    public String getURI() {
        return KBF.PLACEMENT_VALUE.stringValue();
    }

    @Override
    public Value evaluate(ValueFactory vf, Value... args) {
        if (args.length < 2 || args.length > 4 || !(args[0] instanceof Literal list) || !(args[1] instanceof Literal name)) {
            throw new FaceFunction.NoValue(getURI() + ": expects a placement list, a field name and up to two indexes");
        }
        int[] index = PlanValue.indexes(getURI(), args);
        Object value;
        try {
            value = PlacementList.parse(list.getLabel()).value(name.getLabel(), index);
        } catch (IllegalArgumentException e) {
            throw new FaceFunction.NoValue(getURI() + ": " + e.getMessage());
        }
        if (value == null) {
            throw new FaceFunction.NoValue(getURI() + ": no " + name.getLabel());
        }
        return PlanValue.toValue(vf, value);
    }
}
