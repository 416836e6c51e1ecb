package local.kb.grasp.functions;

import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.NormalCells;
import local.kb.grasp.vocab.KBF;

/**
 * {@code kbf:outwardNormalCell(?face, ?toleranceDegrees)}: the cell ("i j k") of a planar
 * face's outward normal in the grid of {@link NormalCells}; the join key that a partner's
 * {@code kbf:partnerNormalCell} meets.
 */
public final class OutwardNormalCell extends FaceFunction {
    @Override
    public String getURI() {
        return KBF.OUTWARD_NORMAL_CELL.stringValue();
    }

    @Override
    int arity() {
        return 1;
    }

    @Override
    int numberArity() {
        return 1;
    }

    @Override
    Value value(ValueFactory valueFactory, FaceGeometry[] faces, double[] numbers) {
        return valueFactory.createLiteral(NormalCells.cell(faces[0], numbers[0]));
    }
}
