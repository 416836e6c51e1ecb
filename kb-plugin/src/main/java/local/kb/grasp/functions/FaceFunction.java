package local.kb.grasp.functions;

import org.eclipse.rdf4j.model.Literal;
import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.query.QueryEvaluationException;
import org.eclipse.rdf4j.query.algebra.evaluation.TripleSource;
import org.eclipse.rdf4j.query.algebra.evaluation.ValueExprEvaluationException;
import org.eclipse.rdf4j.query.algebra.evaluation.function.Function;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.FaceGeometryCache;
import local.kb.grasp.brep.FaceGeometryException;

/**
 * Base of the functions over faces: reads each face once per query evaluation, and turns
 * every geometry problem into a {@link ValueExprEvaluationException} naming the function,
 * so that a BIND leaves its variable unbound instead of failing the whole query.
 */
abstract class FaceFunction implements Function {

    /** Faces live in the store: without a {@code TripleSource} there is nothing to read. */
    @Override
    public Value evaluate(ValueFactory valueFactory, Value... args) {
        throw error("needs the store (called without a TripleSource)");
    }

    @Override
    public Value evaluate(TripleSource source, Value... args) {
        if (args.length != arity() + numberArity()) {
            throw error("expects " + arity() + " face argument(s)"
                    + (numberArity() > 0 ? " and " + numberArity() + " number(s)" : "") + ", got " + args.length);
        }
        try {
            double[] numbers = new double[numberArity()];
            for (int i = 0; i < numbers.length; i++) {
                Value arg = args[arity() + i];
                if (!(arg instanceof Literal literal) || literal.getCoreDatatype().asXSDDatatypeOrNull() == null
                        || !literal.getCoreDatatype().asXSDDatatypeOrNull().isNumericDatatype()) {
                    throw error("argument " + (arity() + i + 1) + " must be a number, not " + arg);
                }
                numbers[i] = literal.doubleValue();
            }
            FaceGeometry[] faces = new FaceGeometry[arity()];
            TripleSourceGraph graph = new TripleSourceGraph(source);
            for (int i = 0; i < faces.length; i++) {
                faces[i] = FaceGeometryCache.get(source, graph, args[i]);
            }
            return numbers.length == 0 ? value(source.getValueFactory(), faces) : value(source.getValueFactory(), faces, numbers);
        } catch (FaceGeometryException e) {
            throw error(e.getMessage());
        } catch (QueryEvaluationException e) {
            throw e; // the store itself failed or the query timed out: not ours to hide
        } catch (RuntimeException e) {
            throw error("failed: " + e);
        }
    }

    /** The number of face arguments, which come first. */
    abstract int arity();

    /** The number of numeric arguments after the faces (a tolerance, an index). */
    int numberArity() {
        return 0;
    }

    /** The value of a function that also takes numbers ({@link #numberArity()} > 0). */
    Value value(ValueFactory valueFactory, FaceGeometry[] faces, double[] numbers) {
        throw new UnsupportedOperationException("takes no numbers");
    }

    /** The function's value for its faces; most are an xsd:double, see {@link #operation}. */
    Value value(ValueFactory valueFactory, FaceGeometry... faces) {
        return valueFactory.createLiteral(operation(faces));
    }

    /** The xsd:double value of a numeric face function (the ones without numbers). */
    double operation(FaceGeometry... faces) {
        throw new UnsupportedOperationException(getURI() + " overrides value instead");
    }

    ValueExprEvaluationException error(String message) {
        return new NoValue(getURI() + ": " + message);
    }

    /**
     * The evaluation error of a face function, without a stack trace: RDF4J only reads its
     * message (a BIND catches it and leaves the variable unbound), and the pair search raises
     * it for most candidates (see {@link FaceGeometryException}).
     */
    static final class NoValue extends ValueExprEvaluationException {
        private static final long serialVersionUID = 1L;

        NoValue(String message) {
            super(message);
        }

        @Override
        public synchronized Throwable fillInStackTrace() {
            return this;
        }
    }
}
