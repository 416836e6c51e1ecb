package local.kb.grasp.jena;

import java.util.List;

import org.apache.jena.sparql.expr.ExprEvalException;
import org.apache.jena.sparql.expr.NodeValue;
import org.apache.jena.sparql.function.FunctionBase;

import local.kb.grasp.poses.PlacementList;

/** {@code kbf:placementValue} for Jena: as {@link local.kb.grasp.functions.PlacementValue}. */
public final class JenaPlacementValue extends FunctionBase {
    @Override
    public void checkBuild(String uri, org.apache.jena.sparql.expr.ExprList args) {
        if (args.size() < 2 || args.size() > 4) {
            throw new org.apache.jena.query.QueryBuildException(uri + ": expects a placement list, a field name and up to two indexes");
        }
    }

    @Override
    public NodeValue exec(List<NodeValue> args) {
        if (!args.get(0).isString() || !args.get(1).isString()) {
            throw new ExprEvalException("kbf:placementValue: expects a placement list and a field name");
        }
        int[] index = new int[args.size() - 2];
        for (int i = 0; i < index.length; i++) {
            if (!args.get(2 + i).isNumber()) {
                throw new ExprEvalException("kbf:placementValue: index " + (i + 1) + " must be a number");
            }
            index[i] = args.get(2 + i).getInteger().intValue();
        }
        Object value;
        try {
            value = PlacementList.parse(args.get(0).getString()).value(args.get(1).getString(), index);
        } catch (IllegalArgumentException e) {
            throw new ExprEvalException("kbf:placementValue: " + e.getMessage());
        }
        if (value == null) {
            throw new ExprEvalException("kbf:placementValue: no " + args.get(1).getString());
        }
        return JenaPlanValue.toNode(value);
    }
}
