package local.kb.grasp.jena;

import org.apache.jena.graph.Graph;
import org.apache.jena.query.QueryBuildException;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.expr.ExprEvalException;
import org.apache.jena.sparql.expr.ExprList;
import org.apache.jena.sparql.expr.NodeValue;
import org.apache.jena.sparql.function.Function;
import org.apache.jena.sparql.function.FunctionEnv;
import org.apache.jena.sparql.util.Context;

import local.kb.grasp.brep.FaceGeometryException;
import local.kb.grasp.poses.PlacementList;
import local.kb.grasp.poses.PlanningException;

/** {@code kbf:restingPlacements} for Jena: as {@link local.kb.grasp.functions.RestingPlacementsFunction}. */
public final class JenaRestingPlacements implements Function {
    @Override
    public void build(String uri, ExprList args, Context context) {
        if (args.size() != 1) {
            throw new QueryBuildException(uri + ": expects 1 argument, got " + args.size());
        }
    }

    @Override
    public NodeValue exec(Binding binding, ExprList args, String uri, FunctionEnv env) {
        Graph graph = env == null ? null : env.getActiveGraph();
        if (graph == null) {
            throw new ExprEvalException(uri + ": needs the store (no active graph)");
        }
        try {
            return NodeValue.makeString(PlacementList.of(env, new JenaGraphAccess(graph), args.get(0).eval(binding, env).asNode()));
        } catch (PlanningException | FaceGeometryException | IllegalArgumentException e) {
            throw new ExprEvalException(uri + ": " + e.getMessage());
        }
    }
}
