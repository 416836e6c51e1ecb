package local.kb.grasp.functions;

import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.NormalCells;
import local.kb.grasp.vocab.KBF;

/**
 * {@code kbf:partnerNormalCell(?face, ?toleranceDegrees, ?corner)}: corner 0..7 of the eight
 * cells ("i j k") in which the outward normal of a face antiparallel to this one within the
 * tolerance can lie ({@link NormalCells}).
 */
public final class PartnerNormalCell extends FaceFunction {
    @Override
    public String getURI() {
        return KBF.PARTNER_NORMAL_CELL.stringValue();
    }

    @Override
    int arity() {
        return 1;
    }

    @Override
    int numberArity() {
        return 2;
    }

    @Override
    Value value(ValueFactory valueFactory, FaceGeometry[] faces, double[] numbers) {
        if (numbers[1] != Math.rint(numbers[1])) {
            throw error("the corner must be an integer 0..7, not " + numbers[1]);
        }
        return valueFactory.createLiteral(NormalCells.partnerCell(faces[0], numbers[0], (int) numbers[1]));
    }
}
