import { ChangeDetectionStrategy, Component, computed, input, output } from '@angular/core';
import { faceLabel, formatNumber, humanize } from '../shared/conditions';
import { localName } from '../sparql/sparql-text';
import { GraspMode } from './planning';
import { approachWords, linkName, notExecutableText, poseReasonText, termText } from './pose-words';
import { GraspPose, PlannedMode, SavedGrasp, ScoreTerm } from './poses';

/** What the card says of the arm at the pose shown (the planner derives it from arm.rq and pose-in-workcell.rq). */
export interface ArmReach {
  /** "Reachable by the UR5e", "Not reachable: 1,009 mm from the robot's base: beyond its 850 mm reach" */
  text: string;
  reachable: boolean;
  /** how the view shows the arm: at the grasp, only its base (no joint values), or not at all (switched off) */
  drawn: 'arm' | 'base' | 'hidden';
  /** mm between where the drawn arm's flange puts the gripper and where the store says it is (null: not drawn) */
  gap: number | null;
  /** the joint values at the grasp, base to flange */
  joints: { name: string; value: string }[];
}

/**
 * The selected match as a grasp: executable or not (and why, in words), its poses one at a
 * time (rank, score, jaw opening, approach, the score terms), the pre-grasp ghost switch, and
 * saving the pose as the part's grasp with this gripper.
 */
@Component({
  selector: 'app-grasp-pose',
  changeDetection: ChangeDetectionStrategy.OnPush,
  templateUrl: './grasp-pose.component.html',
  styleUrl: './grasp-pose.component.css',
})
export class GraspPoseComponent {
  readonly mode = input.required<GraspMode>();
  /** what plan.ru stored for the match (undefined: not planned yet) */
  readonly plan = input<PlannedMode | undefined>();
  readonly poses = input<GraspPose[] | null>(null);
  readonly index = input(-1);
  readonly terms = input<ScoreTerm[]>([]);
  readonly saved = input<SavedGrasp | null>(null);
  readonly busy = input<'saving' | 'clearing' | null>(null);
  readonly showApproach = input(true);
  readonly planning = input(false);
  /** for which placement the poses were planned: "resting on Face 3" (null: not planned yet) */
  readonly resting = input<string | null>(null);
  /** the arm at the pose (null: no arm checked for this gripper, or not read yet) */
  readonly reach = input<ArmReach | null>(null);
  readonly showArm = input(true);
  readonly showGripper = input(true);
  readonly step = output<number>();
  readonly save = output<void>();
  readonly clear = output<void>();
  readonly approachChange = output<boolean>();
  readonly armChange = output<boolean>();
  readonly gripperChange = output<boolean>();
  /** "Show the whole arm": frame the view on the arm and the part */
  readonly wholeArm = output<void>();

  protected readonly pose = computed(() => this.poses()?.[this.index()] ?? null);
  protected readonly why = computed(() => {
    const plan = this.plan();
    return plan && plan.valid && !plan.executable ? notExecutableText(plan.reasons.join('; ')) : null;
  });
  /** the pose shown is one the arm cannot reach (not a collision): the reach line says why, not the collision line */
  protected readonly outOfReach = computed(() => this.reach()?.reachable === false && !this.pose()?.collidingLink);
  protected readonly isSaved = computed(() => !!this.pose() && this.saved()?.pose === this.pose()!.iri);
  protected readonly savedElsewhere = computed(() => !!this.saved() && !this.isSaved());
  protected readonly canSave = computed(() => !!this.pose()?.collisionFree && !this.outOfReach() && !!this.plan()?.executable && !this.busy());
  /**
   * Whether the pose shown is one the robot can carry out. A mode that is not executable shows
   * the pose that came closest, to say why; its score is not comparable with the scores of
   * executable poses (those rank first whatever their score), so the card gives none.
   */
  protected readonly poseExecutable = computed(() => !!this.plan()?.executable && !!this.pose()?.collisionFree && !this.outOfReach());
  /** The pre-grasp opening in words: which way it differs from the grasp's opening, and why. */
  protected readonly preGraspWords = computed(() => /FromInside/.test(this.mode().capabilityClass)
    ? 'the pre-grasp opening: narrower, so that the fingers enter between the faces before they open against them'
    : 'the pre-grasp opening: wider, so that the fingers pass the part before they close on it');
  /** A reason that names the pre-grasp opening: the card explains the term beside it. */
  protected readonly reasonsNamePreGrasp = computed(() => !!this.plan()?.reasons.some((r) => /pre-grasp opening/.test(r))
    || /pre-grasp opening/.test(this.pose()?.reason ?? ''));
  protected readonly termRows = computed(() => this.terms().map((t) => ({ name: t.name, ...termText(t.name, t.value, this.mode().capabilityClass) })));
  protected readonly what = computed(() => `${humanize(localName(this.mode().conditionClass))}: ${faceLabel(this.mode().faces)}`);

  protected readonly formatNumber = formatNumber;
  protected readonly approachWords = approachWords;
  protected readonly linkName = linkName;
  protected readonly poseReasonText = poseReasonText;
}
