package local.kb.grasp.jena;

import java.util.ArrayList;
import java.util.List;

import org.apache.jena.graph.Graph;
import org.apache.jena.query.QueryBuildException;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.expr.ExprEvalException;
import org.apache.jena.sparql.expr.ExprList;
import org.apache.jena.sparql.expr.NodeValue;
import org.apache.jena.sparql.function.Function;
import org.apache.jena.sparql.function.FunctionEnv;
import org.apache.jena.sparql.util.Context;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.FaceGeometryCache;
import local.kb.grasp.brep.FaceGeometryException;

/**
 * Base of the face functions for Jena ARQ: the face is read from the query's active graph
 * (through the same geometry code as RDF4J) and cached per execution context; geometry
 * problems become {@link ExprEvalException}s, so a BIND leaves its variable unbound.
 */
abstract class JenaFaceFunction implements Function {
    private final int arity;
    private final int numberArity;

    JenaFaceFunction(int arity) {
        this(arity, 0);
    }

    /** {@code arity} faces first, then {@code numberArity} numbers (a tolerance, an index). */
    JenaFaceFunction(int arity, int numberArity) {
        this.arity = arity;
        this.numberArity = numberArity;
    }

    @Override
    public void build(String uri, ExprList args, Context context) {
        if (args.size() != arity + numberArity) {
            throw new QueryBuildException(uri + ": expects " + arity + " face argument(s)"
                    + (numberArity > 0 ? " and " + numberArity + " number(s)" : "") + ", got " + args.size());
        }
    }

    @Override
    public NodeValue exec(Binding binding, ExprList args, String uri, FunctionEnv env) {
        Graph graph = env == null ? null : env.getActiveGraph();
        if (graph == null) {
            throw new ExprEvalException(uri + ": needs the store (no active graph)");
        }
        JenaGraphAccess access = new JenaGraphAccess(graph);
        List<FaceGeometry> faces = new ArrayList<>(arity);
        try {
            double[] numbers = new double[numberArity];
            for (int i = 0; i < numberArity; i++) {
                NodeValue n = args.get(arity + i).eval(binding, env);
                if (!n.isNumber()) {
                    throw new ExprEvalException(uri + ": argument " + (arity + i + 1) + " must be a number, not " + n);
                }
                numbers[i] = n.getDouble();
            }
            for (int i = 0; i < arity; i++) {
                NodeValue face = args.get(i).eval(binding, env);
                faces.add(FaceGeometryCache.get(env, access, face.asNode()));
            }
            return numberArity == 0 ? value(faces) : value(faces, numbers);
        } catch (FaceGeometryException e) {
            throw new ExprEvalException(uri + ": " + e.getMessage());
        } catch (ExprEvalException e) {
            throw e;
        } catch (RuntimeException e) {
            throw new ExprEvalException(uri + ": failed: " + e, e);
        }
    }

    /** The function's value for its faces (most are an xsd:double). */
    NodeValue value(List<FaceGeometry> faces) {
        throw new UnsupportedOperationException("takes numbers too");
    }

    /** The value of a function that also takes numbers. */
    NodeValue value(List<FaceGeometry> faces, double[] numbers) {
        throw new UnsupportedOperationException("takes no numbers");
    }
}
