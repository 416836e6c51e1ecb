package local.kb.grasp.poses;

/** The pose planner cannot work on its input (missing gripper model, unreadable geometry). */
public final class PlanningException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public PlanningException(String message) {
        super(message);
    }
}
