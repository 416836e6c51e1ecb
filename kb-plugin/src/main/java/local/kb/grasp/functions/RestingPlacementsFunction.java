package local.kb.grasp.functions;

import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;
import org.eclipse.rdf4j.query.QueryEvaluationException;
import org.eclipse.rdf4j.query.algebra.evaluation.TripleSource;
import org.eclipse.rdf4j.query.algebra.evaluation.function.Function;

import local.kb.grasp.brep.FaceGeometryException;
import local.kb.grasp.poses.PlacementList;
import local.kb.grasp.poses.PlanningException;
import local.kb.grasp.vocab.KBF;

/**
 * {@code kbf:restingPlacements(?object)}: the object's stable resting placements on the table, most
 * stable first, packed into one string that {@code kbf:placementValue} reads
 * ({@code sparql/annotation/30-resting-placements.ru}).
 */
public final class RestingPlacementsFunction implements Function {
    @Override
    public String getURI() {
        return KBF.RESTING_PLACEMENTS.stringValue();
    }

    @Override
    public Value evaluate(ValueFactory valueFactory, Value... args) {
        throw new FaceFunction.NoValue(getURI() + ": needs the store (called without a TripleSource)");
    }

    @Override
    public Value evaluate(TripleSource source, Value... args) {
        if (args.length != 1) {
            throw new FaceFunction.NoValue(getURI() + ": expects the object, got " + args.length + " arguments");
        }
        try {
            return source.getValueFactory().createLiteral(PlacementList.of(source, new TripleSourceGraph(source), args[0]));
        } catch (PlanningException | FaceGeometryException | IllegalArgumentException e) {
            throw new FaceFunction.NoValue(getURI() + ": " + e.getMessage());
        } catch (QueryEvaluationException e) {
            throw e;
        } catch (RuntimeException e) {
            throw new FaceFunction.NoValue(getURI() + ": failed: " + e);
        }
    }
}
