package local.kb.grasp.functions;

import org.eclipse.rdf4j.model.Value;
import org.eclipse.rdf4j.model.ValueFactory;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.NormalCells;
import local.kb.grasp.vocab.KBF;

/**
 * {@code kbf:antiparallelGap(?face1, ?face2, ?toleranceDegrees)}: the signed distance (mm,
 * xsd:double) between the planes of two planar faces whose outward normals are antiparallel
 * within the tolerance; positive when they face each other. Unbound (an error) for any other
 * pair.
 */
public final class AntiparallelGap extends FaceFunction {
    @Override
    public String getURI() {
        return KBF.ANTIPARALLEL_GAP.stringValue();
    }

    @Override
    int arity() {
        return 2;
    }

    @Override
    int numberArity() {
        return 1;
    }

    @Override
    Value value(ValueFactory valueFactory, FaceGeometry[] faces, double[] numbers) {
        return valueFactory.createLiteral(NormalCells.antiparallelGap(faces[0], faces[1], numbers[0]));
    }
}
