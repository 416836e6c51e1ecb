package local.kb.grasp.planning;

import java.util.List;
import java.util.OptionalDouble;
import java.util.Set;

/**
 * One match of a gripper's grasping capability with an object's geometric condition: a
 * grasp mode when it is valid. Invalid ones keep their reasons (docs/design.md "Matching").
 *
 * @param score mean of the feasibility scores of the capability's value checks that name a
 *              method; empty when none does (such modes rank after scored ones)
 */
public record GraspMode(
        String capability,
        String capabilityClass,
        String condition,
        String conditionClass,
        Set<String> faces,
        boolean valid,
        List<String> reasons,
        OptionalDouble score) {
}
