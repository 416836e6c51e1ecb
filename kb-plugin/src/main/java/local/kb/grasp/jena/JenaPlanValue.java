package local.kb.grasp.jena;

import java.util.List;

import org.apache.jena.graph.NodeFactory;
import org.apache.jena.sparql.expr.ExprEvalException;
import org.apache.jena.sparql.expr.NodeValue;
import org.apache.jena.sparql.function.FunctionBase;

import local.kb.grasp.poses.ModePlan;

/** {@code kbf:planValue} for Jena: as {@link local.kb.grasp.functions.PlanValue}. */
public final class JenaPlanValue extends FunctionBase {
    @Override
    public void checkBuild(String uri, org.apache.jena.sparql.expr.ExprList args) {
        if (args.size() < 2 || args.size() > 5) {
            throw new org.apache.jena.query.QueryBuildException(uri + ": expects a plan, a field name and up to three indexes");
        }
    }

    @Override
    public NodeValue exec(List<NodeValue> args) {
        if (!args.get(0).isString() || !args.get(1).isString()) {
            throw new ExprEvalException("kbf:planValue: expects a plan and a field name");
        }
        int[] index = new int[args.size() - 2];
        for (int i = 0; i < index.length; i++) {
            if (!args.get(2 + i).isNumber()) {
                throw new ExprEvalException("kbf:planValue: index " + (i + 1) + " must be a number");
            }
            index[i] = args.get(2 + i).getInteger().intValue();
        }
        Object value;
        try {
            value = ModePlan.parse(args.get(0).getString()).value(args.get(1).getString(), index);
        } catch (IllegalArgumentException e) {
            throw new ExprEvalException("kbf:planValue: " + e.getMessage());
        }
        if (value == null) {
            throw new ExprEvalException("kbf:planValue: no " + args.get(1).getString());
        }
        return toNode(value);
    }

    /** A plan's or placement list's field as a Jena value. */
    static NodeValue toNode(Object value) {
        if (value instanceof Boolean b) {
            return NodeValue.makeBoolean(b);
        }
        if (value instanceof Integer i) {
            return NodeValue.makeInteger(i);
        }
        if (value instanceof Double d) {
            return NodeValue.makeDouble(d);
        }
        if (value instanceof ModePlan.Iri iri) {
            return NodeValue.makeNode(NodeFactory.createURI(iri.iri()));
        }
        return NodeValue.makeString(value.toString());
    }
}
