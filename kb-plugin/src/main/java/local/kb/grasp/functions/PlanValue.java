package local.kb.grasp.functions;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.query.algebra.evaluation.function.Function;

import local.kb.grasp.poses.ModePlan;
import local.kb.grasp.vocab.KBF;

/**
 * {@code kbf:planValue(?plan, "field", ?rank?, ?i?, ?j?)}: one field of a plan made by
 * {@code kbf:graspPlan} (fields in sparql/README.md); unbound where the plan has no such value.
 */
public final class PlanValue implements Function {
    @Override
    public String getURI() {
        return KBF.PLAN_VALUE.stringValue();
    }

    @Override
    public Value evaluate(ValueFactory vf, Value... args) {
        if (args.length < 2 || !(args[0] instanceof Literal plan) || !(args[1] instanceof Literal name)) {
            throw new FaceFunction.NoValue(getURI() + ": expects a plan, a field name and up to three indexes");
        }
        int[] index = PlanValue.indexes(getURI(), args);
        Object value;
        try {
            value = ModePlan.parse(plan.getLabel()).value(name.getLabel(), index);
        } catch (IllegalArgumentException e) {
            throw new FaceFunction.NoValue(getURI() + ": " + e.getMessage());
        }
        if (value == null) {
            throw new FaceFunction.NoValue(getURI() + ": no " + name.getLabel());
        }
        return toValue(vf, value);
    }

    /** The integer indexes after a packed value's first two arguments (the list, the field name). */
    static int[] indexes(String uri, Value[] args) {
        int[] index = new int[args.length - 2];
        for (int i = 0; i < index.length; i++) {
            if (!(args[2 + i] instanceof Literal n)) {
                throw new FaceFunction.NoValue(uri + ": index " + (i + 1) + " must be a number");
            }
            try {
                index[i] = n.intValue();
            } catch (NumberFormatException e) {
                throw new FaceFunction.NoValue(uri + ": index " + (i + 1) + " must be an integer, not " + n);
            }
        }
        return index;
    }

    /** A plan's or placement list's field as an RDF value: boolean, integer, double, IRI or string. */
    static Value toValue(ValueFactory vf, Object value) {
        if (value instanceof Boolean b) {
            return vf.createLiteral(b);
        }
        if (value instanceof Integer i) {
            return vf.createLiteral(java.math.BigInteger.valueOf(i));
        }
        if (value instanceof Double d) {
            return vf.createLiteral(d);
        }
        if (value instanceof ModePlan.Iri iri) {
            return vf.createIRI(iri.iri());
        }
        return vf.createLiteral(value.toString());
    }
}
