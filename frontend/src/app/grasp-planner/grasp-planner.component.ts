import { ChangeDetectionStrategy, Component, DestroyRef, computed, effect, inject, input, signal, untracked, viewChild } from '@angular/core';
import { NgTemplateOutlet } from '@angular/common';
import { Router, RouterLink } from '@angular/router';
import { Group, Mesh, Object3D } from 'three';
import { BrepMaterials, BrepObject } from '../brep/brep-owl-loader';
import { BrepService } from '../brep/brep.service';
import { FaceHighlight, FacePick, LegendEntry, PartViewerComponent } from '../part-viewer/part-viewer.component';
import { Material, PartMaterial, densityText, materialOption } from '../parts/materials';
import { MaterialsService } from '../parts/materials.service';
import { PartSummary, PartsService } from '../parts/parts.service';
import { PickLocation, pickLocationText, readPickLocation, samePickLocation } from '../parts/pick-location';
import { PickLocationService } from '../parts/pick-location.service';
import { faceLabel, faceName, formatNumber, humanize, paramText } from '../shared/conditions';
import { StoreErrorComponent } from '../shared/store-error.component';
import { KbError } from '../sparql/kb-error';
import { localName } from '../sparql/sparql-text';
import { Arm, ArmAtPose, armJoints, armPoses, degreesText, gripperOnArm, invertRigid, jointWords, objectInWorkcell, origin, originGap,
  reachText } from './arm';
import { ARM_JOINT_COLOR, ARM_LINK_COLOR, ArmScene } from './arm-scene';
import { GraspPlannerService, GripperLinks, GripperSummary } from './grasp-planner.service';
import { ArmReach, GraspPoseComponent } from './grasp-pose.component';
import { ExportFormat } from './robot-export';
import { RobotExportService } from './robot-export.service';
import { GHOST_COLOR, GraspScene, TABLE_COLOR, putTableUnder, restOn, tableUnder, toMatrix4 } from './grasp-scene';
import { viewAcrossJaws } from './pose-view';
import { RestingPlacement, currentPlacement, placementOnFace, placementOption, restingText } from './placements';
import { Capability, GraspMode, GripperInfo, rangeText, statusLine } from './planning';
import { contactText, linkName, mainCause } from './pose-words';
import {
  GraspPose, GripperJoints, IDENTITY, Mat4, PlannedMode, SavedGrasp, ScoreTerm, multiply, orderByPlan, planIsCurrent, plannedFor, preGraspPlacements,
} from './poses';

export const MATCH_COLOR = '#f97316';
const NO_GRASP = '#d62828';
/** How often a plan is sent again while the store's planner is full (each after the Retry-After it gave). */
const BUSY_RETRIES = 5;
/** the gripper's contact links (fingers, suction cup) at the pose */
export const FINGER_COLOR = '#2563eb';
const BODY_COLOR = '#6b7683';
/** the link that collides, at a pose that is not collision-free */
export const COLLISION_COLOR = '#c026d3';

/** modes.rq and selected-grasp.rq of the pair; fresh: planned just now */
interface StoredPlan {
  plan: Map<string, PlannedMode>;
  saved: SavedGrasp | null;
  fresh: boolean;
}

interface ModePoses {
  mode: string;
  poses: GraspPose[];
  terms: Map<string, ScoreTerm[]>;
}

/** Two frames after now: the part handed to the view has been drawn. */
const afterTwoFrames = () => new Promise<void>((resolve) => {
  requestAnimationFrame(() => requestAnimationFrame(() => resolve()));
  setTimeout(resolve, 1000); // a hidden tab draws no frames: plan anyway
});

@Component({
  selector: 'app-grasp-planner',
  imports: [PartViewerComponent, RouterLink, NgTemplateOutlet, StoreErrorComponent, GraspPoseComponent],
  changeDetection: ChangeDetectionStrategy.OnPush,
  templateUrl: './grasp-planner.component.html',
  styleUrl: './grasp-planner.component.css',
})
export class GraspPlannerComponent {
  /** route parameter (part IRI) and query parameters: the state a deep link restores */
  readonly id = input.required<string>();
  readonly gripper = input<string | undefined>();
  readonly view = input<string | undefined>();
  readonly match = input<string | undefined>();
  readonly invalid = input<string | undefined>();
  /** the rank of the pose shown, within the selected match */
  readonly pose = input<string | undefined>();

  private readonly planner = inject(GraspPlannerService);
  private readonly brep = inject(BrepService);
  private readonly partsService = inject(PartsService);
  private readonly materialsService = inject(MaterialsService);
  private readonly pickLocations = inject(PickLocationService);
  private readonly robotExport = inject(RobotExportService);
  private readonly router = inject(Router);
  private readonly viewer = viewChild(PartViewerComponent);

  protected readonly grippers = signal<GripperSummary[]>([]);
  protected readonly grippersError = signal<unknown>(null);
  protected readonly part = signal<BrepObject | null>(null);
  protected readonly summary = signal<PartSummary | null>(null);
  protected readonly notFound = signal(false);
  protected readonly partError = signal<unknown>(null);
  protected readonly gripperInfo = signal<GripperInfo | null>(null);
  protected readonly modes = signal<GraspMode[] | null>(null);
  protected readonly planStep = signal<string | null>(null);
  protected readonly planError = signal<unknown>(null);
  protected readonly geometryError = signal<unknown>(null);
  /** what plan.ru stored for the pair, by match key (null: not read yet) */
  protected readonly planned = signal<Map<string, PlannedMode> | null>(null);
  protected readonly posePlanError = signal<unknown>(null);
  protected readonly planNotice = signal<string | null>(null);
  /**
   * How long plan.ru has run so far, shown instead of a guess ("a few seconds" was
   * 30 s on a busy store); the clock ticks once a second while planning.
   */
  private readonly planningSince = signal(0);
  /** seconds until plan.ru is sent again, while the store's planner is busy with other operators' plans */
  protected readonly planWaiting = signal<number | null>(null);
  private readonly clock = signal(0);
  protected readonly planningSeconds = computed(() => Math.max(0, Math.floor((this.clock() - this.planningSince()) / 1000)));
  /** planning again failed and the plan stored before is what the panel shows (nothing changed in the store) */
  protected readonly planKept = signal(false);
  protected readonly planning = signal(false);
  protected readonly saved = signal<SavedGrasp | null>(null);
  protected readonly links = signal<GripperLinks | null>(null);
  protected readonly joints = signal<GripperJoints | null>(null);
  protected readonly scene = signal<GraspScene | null>(null);
  protected readonly modePoses = signal<ModePoses | null>(null);
  protected readonly posesError = signal<unknown>(null);
  protected readonly showApproach = signal(true);
  /** the gripper at the pose (off: the part and the contact alone, the pads still painted on the part's faces) */
  protected readonly showGripper = signal(true);
  /** at a pose the camera looks across the jaws at the contact (the body above, out of the line of sight) */
  protected readonly poseView = computed(() => {
    const pose = this.currentPose();
    if (!pose) return null;
    const fingers = [...this.contactLinks()].map((l) => pose.placements.get(l)).filter((m): m is Mat4 => !!m);
    return viewAcrossJaws(pose.approach, fingers, this.placement()?.transformation ?? IDENTITY);
  });
  /** the workcell's arm for the gripper (arm.rq; null: none, or not read yet) and its solids */
  protected readonly arm = signal<Arm | null>(null);
  protected readonly armScene = signal<ArmScene | null>(null);
  /** what the store says of a pose and the arm (pose-in-workcell.rq, configurations.rq): the shown pose's once read */
  protected readonly armAt = signal<ArmAtPose | null>(null);
  protected readonly armError = signal<unknown>(null);
  protected readonly showArm = signal(true);
  protected readonly busy = signal<'saving' | 'clearing' | null>(null);
  protected readonly saveError = signal<unknown>(null);
  protected readonly partName = computed(() => this.summary()?.label ?? (this.notFound() ? 'Part not found' : '…'));
  /** how the part can rest on the table, most stable first (placements.rq; empty: none stored, it is drawn as drawn) */
  protected readonly placements = signal<RestingPlacement[]>([]);
  /** the placement the planner plans for and the view draws (the same IRI read again is the same placement) */
  protected readonly placement = computed(() => currentPlacement(this.placements()), { equal: (a, b) => a?.iri === b?.iri });
  protected readonly materials = signal<Material[]>([]);
  protected readonly material = signal<PartMaterial | null>(null);
  protected readonly materialShown = computed(() => this.materials().find((m) => m.iri === this.material()?.material));
  /** a face of the part clicked in the view, and the placement that rests the part on it (none: it cannot rest on it) */
  protected readonly clickedFace = signal<{ face: string; name: string; placement?: RestingPlacement } | null>(null);
  /** where the part stands on the table (pick-location.rq; null: not read yet) */
  protected readonly pickLocation = signal<PickLocation | null>(null);
  /** why what the operator typed for it cannot be used */
  protected readonly pickProblem = signal<string | null>(null);
  /** where the arm's base stands on the table (its chain at rest), the reference of the pick location */
  protected readonly robotBase = computed(() => {
    const arm = this.arm();
    if (!arm) return null;
    const poses = armPoses(arm, new Map());
    const table = poses.get(arm.table), base = poses.get(arm.robot);
    return table && base ? origin(multiply(invertRigid(table), base)) : null;
  });
  protected readonly pickNote = computed(() => {
    const loc = this.pickLocation(), arm = this.arm(), base = this.robotBase();
    if (!loc) return '';
    const where = loc.stated ? 'Set for this part' : 'The workcell\'s default place';
    const robot = arm && base ? `; the ${arm.name}'s base stands at x ${formatNumber(base[0], 1)} mm, y ${formatNumber(base[1], 1)} mm`
      + (arm.reach ? ` and reaches ${formatNumber(arm.reach, 0)} mm` : '') : '';
    return `${where} on the table (mm, degrees about the vertical)${robot}. Moving the part plans it again.`;
  });
  protected readonly exportFormat = signal<ExportFormat>('yaml');
  protected readonly exporting = signal(false);
  protected readonly exportError = signal<unknown>(null);
  /** a change of the part's facts under way (the store's update, then reading it back) */
  protected readonly changing = signal<'placement' | 'material' | 'pickLocation' | null>(null);
  protected readonly factsError = signal<unknown>(null);
  /** no new choice while one is stored or the part is planned */
  protected readonly factsLocked = computed(() => !!this.changing() || this.planning() || !!this.planStep());
  /**
   * The part's frame as it rests on the table: the part, and the gripper at its pose and its ghost
   * (poses are in the object's frame), in one group whose matrix is the placement's. One group per
   * part, so a placement change moves the same objects (the view keeps its camera; the planner
   * fits it once).
   */
  protected readonly resting = computed<Group | null>(() => {
    const part = this.part();
    if (!part) return null;
    const frame = new Group();
    frame.name = 'the part as it rests on the table';
    frame.add(part);
    return frame;
  });
  /** the table the part rests on (the placement's z = 0; without one, under its lowest point), drawn with the gripper */
  protected readonly table = computed<Mesh | null>(() => {
    const part = this.part();
    return part ? tableUnder(part) : null;
  });

  protected readonly byScore = computed(() => this.view() === 'score');
  protected readonly showInvalid = computed(() => this.invalid() === '1');
  protected readonly status = computed(() => (this.modes() ? statusLine(this.modes()!) : ''));
  /** the matches in the plan's rank order once it is there (executable first), before that by feasibility */
  protected readonly rankedModes = computed(() => orderByPlan(this.modes() ?? [], this.planned()));
  protected readonly visibleModes = computed(() => this.rankedModes().filter((m) => m.valid || this.showInvalid()));
  protected readonly categories = computed(() => {
    const info = this.gripperInfo();
    if (!info) return [];
    return info.capabilities.map((cap) => ({
      cap, modes: this.visibleModes().filter((m) => m.capability === cap.iri),
    }));
  });
  /** the selected match: from the URL, else the saved grasp's, else the best one */
  protected readonly selected = computed<GraspMode | null>(() => {
    const modes = this.rankedModes();
    if (!modes.length) return null;
    const key = this.match();
    const fromUrl = key ? modes.find((m) => m.key === key) : undefined;
    if (fromUrl) return fromUrl;
    const saved = this.saved(), planned = this.planned();
    const savedMode = saved && planned ? modes.find((m) => planned.get(m.key)?.iri === saved.mode) : undefined;
    return savedMode ?? (modes[0].valid ? modes[0] : null);
  });
  protected readonly selectedPlan = computed(() => {
    const m = this.selected();
    return m ? this.planned()?.get(m.key) : undefined;
  });
  protected readonly poses = computed(() => {
    const loaded = this.modePoses(), plan = this.selectedPlan();
    return loaded && plan && loaded.mode === plan.iri ? loaded.poses : null;
  });
  /** the pose shown: the URL's rank, else the saved pose, else the best */
  protected readonly poseIndex = computed(() => {
    const poses = this.poses();
    if (!poses?.length) return -1;
    const rank = Number(this.pose());
    const byRank = rank ? poses.findIndex((p) => p.rank === rank) : -1;
    if (byRank >= 0) return byRank;
    const saved = this.saved();
    const bySaved = saved ? poses.findIndex((p) => p.iri === saved.pose) : -1;
    return Math.max(bySaved, 0);
  });
  protected readonly currentPose = computed(() => this.poses()?.[this.poseIndex()] ?? null);
  protected readonly currentTerms = computed(() => {
    const pose = this.currentPose();
    return pose ? this.modePoses()?.terms.get(pose.iri) ?? [] : [];
  });
  protected readonly planStatus = computed(() => {
    const planned = this.planned(), modes = this.modes();
    if (!planned?.size || !modes) return null;
    const valid = modes.filter((m) => m.valid);
    const executable = valid.filter((m) => planned.get(m.key)?.executable).length;
    return { executable, valid: valid.length };
  });
  protected readonly savedKey = computed(() => {
    const saved = this.saved(), planned = this.planned();
    if (!saved || !planned) return null;
    return [...planned.values()].find((p) => p.iri === saved.mode)?.key ?? null;
  });
  /** the store's word on the arm at the pose shown (null: not read yet, or another pose) */
  private readonly shownArmAt = computed(() => {
    const at = this.armAt(), pose = this.currentPose();
    return at && pose && at.pose === pose.iri ? at : null;
  });
  /**
   * The arm at the shown pose's grasp configuration: every node's pose in the workcell's frame, the
   * part's frame there (workcellPose · gripperPose⁻¹), and how far the drawn flange puts the gripper
   * from where the store says it is (its inverse kinematics against this forward kinematics). A pose
   * the arm cannot reach has no configuration: only the base is drawn.
   */
  private readonly armDrawing = computed(() => {
    const arm = this.arm(), at = this.shownArmAt();
    if (!arm || !at?.workcellPose) return null;
    const q = at.configurations.get('grasp');
    const poses = armPoses(arm, q ?? new Map());
    return { at, q, poses, object: objectInWorkcell(at)!, gap: q ? originGap(gripperOnArm(arm, poses), at.workcellPose) : null };
  });
  /** what the grasp card says of the arm */
  protected readonly reach = computed<ArmReach | null>(() => {
    const arm = this.arm(), at = this.shownArmAt(), pose = this.currentPose(), drawing = this.armDrawing();
    const text = arm && at ? reachText(arm.name, at, !!pose?.collidingLink) : null;
    if (!arm || !at || !text) return null;
    const q = drawing?.q;
    return {
      text, reachable: !!at.reachable, gap: drawing?.gap ?? null,
      drawn: !this.showArm() || !drawing ? 'hidden' : q ? 'arm' : 'base',
      joints: q ? armJoints(arm).filter((j) => q.has(j.iri)).map((j) => ({ name: jointWords(j.name), value: degreesText(q.get(j.iri)!) })) : [],
    };
  });
  /** the contact links of the selected match's capability (fingers, cup) */
  private readonly contactLinks = computed(() => new Set(this.capOf(this.selected())?.fingers.keys() ?? []));

  /**
   * The part resting on its table, and at a pose the gripper's links where poses.rq places them
   * with their pre-grasp ghost, in the part's frame. (Placing the part and the links is part of
   * deriving what the view shows: the same objects move, so the view keeps the operator's camera.)
   */
  protected readonly objects = computed<Object3D[]>(() => {
    const part = this.part(), frame = this.resting(), table = this.table(), scene = this.scene(), pose = this.currentPose();
    if (!part || !frame) return [];
    const matrix = this.placement()?.transformation ?? null;
    restOn(frame, matrix);
    // the table comes with the gripper: its see-through material is one more shader to compile, which
    // the part's first frame need not wait for, and the view reframes once, not twice
    const placed: Object3D[] = [];
    let armShown = false;
    if (table && scene && pose) {
      const ghost = this.showApproach() ? preGraspPlacements(pose, this.joints(), this.links()?.own ?? new Map()) : null;
      scene.place(pose.placements, ghost);
      if (!this.poseShown) {
        this.poseShown = true;
        performance.mark('planner-pose-shown'); // the GUI benchmark reads it
      }
      // the links that do not touch the part fade: the fingers and the contact are what the operator judges
      const contact = this.contactLinks();
      for (const [iri, link] of scene.links) link.mesh.material = contact.has(iri) ? BrepMaterials.shared.faces : BrepMaterials.shared.xray;
      // hidden, not removed: the view keeps its framing (and the operator's camera) when the gripper is switched off
      scene.gripper.visible = scene.ghost.visible = this.showGripper();
      placed.push(scene.gripper);
      if (ghost) placed.push(scene.ghost);
      const arm = this.armScene(), drawing = this.armDrawing();
      if (arm && drawing && this.showArm()) {
        // the arm in the workcell's frame, put in the part's: the inverse of where the part stands in the workcell
        arm.place(drawing.poses, origin(drawing.object), !drawing.q);
        arm.group.matrixAutoUpdate = false;
        arm.group.matrix.copy(toMatrix4(invertRigid(drawing.object)));
        arm.group.matrixWorldNeedsUpdate = true;
        // the view keeps framing the part and the gripper ("Show the whole arm" frames it all)
        arm.group.userData['unframed'] = true;
        placed.push(arm.group);
        armShown = true;
      }
    }
    for (const child of [...frame.children]) if (child !== part && !placed.includes(child)) frame.remove(child);
    for (const o of placed) if (o.parent !== frame) frame.add(o);
    if (!placed.length || !table) return [frame];
    putTableUnder(table, part, matrix);
    // the workcell's table under the arm and the part takes its place (still framed, so the view frames the same)
    table.visible = !armShown;
    return [frame, table];
  });
  protected readonly highlights = computed<FaceHighlight[]>(() => {
    const m = this.selected();
    const noGrasp = new Set(this.part()?.faces.filter((f) => f.noGrasp).map((f) => f.iri) ?? []);
    const out: FaceHighlight[] = [{ faces: [...noGrasp], color: NO_GRASP }];
    const scene = this.scene(), pose = this.currentPose();
    if (scene && pose) {
      const contact = this.contactLinks();
      for (const [iri, link] of scene.links) {
        const color = iri === pose.collidingLink ? COLLISION_COLOR : contact.has(iri) ? FINGER_COLOR : BODY_COLOR;
        out.push({ faces: link.faces.map((f) => f.iri), color });
      }
    }
    if (m) {
      const cap = this.capOf(m);
      // the finger pads too, unless their finger is the colliding link (that one is all magenta)
      const colliding = pose?.collidingLink ? scene?.links.get(pose.collidingLink) : undefined;
      const pads = (cap?.faces ?? []).filter((f) => colliding?.faceIndex(f) === undefined);
      // the face to grip in the match colour; a noGrasp face of an invalid match stays red, outlined: the reason shows
      out.push({ faces: [...m.faces.filter((f) => !noGrasp.has(f)), ...pads], color: MATCH_COLOR });
      out.push({ faces: m.faces.filter((f) => noGrasp.has(f)), color: MATCH_COLOR, style: 'outline' });
    }
    return out;
  });
  protected readonly focusFaces = computed(() => this.selected()?.faces ?? []);
  protected readonly legend = computed<LegendEntry[]>(() => {
    const pose = this.currentPose();
    const contact = [...this.contactLinks()].map(linkName);
    const fingers = contact.length && contact.every((n) => n.endsWith('finger')) ? 'fingers' : contact.join(', ') || 'fingers';
    const out: LegendEntry[] = [{ label: pose ? 'selected match (faces and pads)' : 'selected match', color: MATCH_COLOR },
      { label: 'noGrasp face', color: NO_GRASP }];
    if (this.selected() && !this.selected()!.valid) out.push({ label: 'noGrasp face of the selected match', color: MATCH_COLOR, outline: true });
    if (pose && this.showGripper()) {
      out.push({ label: `gripper ${fingers}`, color: FINGER_COLOR }, { label: 'gripper body (see-through)', color: BODY_COLOR });
      if (pose.collidingLink) out.push({ label: `colliding link (${linkName(pose.collidingLink)})`, color: COLLISION_COLOR });
      if (this.showApproach()) out.push({ label: 'pre-grasp pose (outline)', color: GHOST_COLOR });
    }
    if (pose) out.push({ label: 'table', color: TABLE_COLOR });
    const reach = this.reach();
    if (reach && reach.drawn !== 'hidden') {
      const name = this.arm()?.name ?? 'arm';
      out.push({ label: reach.drawn === 'arm' ? `${name} (arm)` : `${name}'s base`, color: ARM_LINK_COLOR });
      if (reach.drawn === 'arm') out.push({ label: `${name}'s joints`, color: ARM_JOINT_COLOR });
    }
    return out;
  });
  protected readonly rangeText = rangeText;
  protected readonly faceName = faceName;
  protected readonly localName = localName;
  protected readonly faceLabel = faceLabel;
  protected readonly paramText = paramText;
  protected readonly humanize = humanize;
  protected readonly mainCause = mainCause;
  protected readonly placementOption = placementOption;
  protected readonly materialOption = materialOption;
  protected readonly densityText = densityText;
  protected readonly formatNumber = formatNumber;
  /** "resting on Face 3": for which placement the selected match's poses were planned (the grasp card says it) */
  protected readonly plannedResting = computed(() => {
    const plan = this.selectedPlan();
    return plan ? restingText(plan.placement, this.placements()) : null;
  });

  /** resolves once the part is drawn: planning (seconds of store CPU) waits for it, so the first frame stays fast */
  private partDrawn: Promise<void> = Promise.resolve();
  private readonly poseCache = new Map<string, Promise<Omit<ModePoses, 'mode'>>>();
  private poseShown = false;

  constructor() {
    void this.loadGrippers();
    effect(() => {
      const id = this.id();
      untracked(() => void this.loadPart(id));
    });
    effect(() => {
      const id = this.id();
      const gripper = this.gripper();
      untracked(() => void this.loadGripper(id, gripper));
    });
    effect(() => {
      const plan = this.selectedPlan();
      untracked(() => void this.loadPoses(plan));
    });
    effect(() => {
      const pose = this.currentPose()?.iri;
      untracked(() => void this.loadArmAt(pose));
    });
    const tick = setInterval(() => this.planning() && this.clock.set(Date.now()), 1000);
    inject(DestroyRef).onDestroy(() => {
      clearInterval(tick);
      this.armScene()?.dispose();
      const table = this.table();
      table?.geometry.dispose();
      (table?.material as { dispose(): void } | undefined)?.dispose();
    });
  }

  private async loadGrippers(): Promise<void> {
    try {
      this.grippers.set(await this.planner.grippers());
    } catch (e) {
      this.grippersError.set(e);
    }
  }

  private async loadPart(partIri: string): Promise<void> {
    this.part.set(null);
    this.summary.set(null);
    this.notFound.set(false);
    this.partError.set(null);
    this.placements.set([]);
    this.material.set(null);
    this.pickLocation.set(null);
    this.pickProblem.set(null);
    this.factsError.set(null);
    const shape = this.brep.load(partIri);
    shape.catch(() => undefined);
    // (a few rows: asked beside the shape, so the part's first frame already shows it resting on its face)
    const placements = this.planner.placements(partIri);
    placements.catch(() => undefined);
    let drawn!: () => void;
    this.partDrawn = new Promise<void>((resolve) => (drawn = resolve));
    let shown = false;
    try {
      const s = await this.partsService.summary(partIri);
      if (partIri !== this.id()) return;
      if (!s) {
        this.notFound.set(true);
        return;
      }
      this.summary.set(s);
      const part = await shape;
      let resting: RestingPlacement[] = [];
      try {
        resting = await placements;
      } catch (e) {
        // drawn as drawn, and said why
        this.factsError.set(e);
      }
      if (partIri !== this.id()) return;
      part.label = s.label;
      this.placements.set(resting);
      this.part.set(part);
      shown = true;
      void afterTwoFrames().then(drawn);
      void this.partDrawn.then(() => this.loadMaterial(partIri));
      void this.partDrawn.then(() => this.loadPickLocation(partIri));
    } catch (e) {
      if (partIri === this.id()) this.partError.set(e);
    } finally {
      // planning need not wait for a part that will not be drawn
      if (!shown) drawn();
    }
  }

  private token = 0;
  private async loadGripper(partIri: string, gripperIri: string | undefined): Promise<void> {
    const token = ++this.token;
    this.gripperInfo.set(null);
    this.modes.set(null);
    this.planError.set(null);
    this.geometryError.set(null);
    this.planned.set(null);
    this.posePlanError.set(null);
    this.planNotice.set(null);
    this.planning.set(false);
    this.saved.set(null);
    this.saveError.set(null);
    this.links.set(null);
    this.joints.set(null);
    this.scene.set(null);
    this.modePoses.set(null);
    this.poseCache.clear();
    this.armScene()?.dispose();
    this.arm.set(null);
    this.armScene.set(null);
    this.armError.set(null);
    this.forgetArmAt();
    if (!gripperIri) return;
    // capabilities first, then the matches fill in, then the planned poses; what the part's first frame
    // does not need (the stored plan, the gripper's shapes) is asked for once the part is drawn, while
    // the matches are still computed
    // the stored plan, once the part is drawn; when there is none (never planned, or dropped by a noGrasp
    // change) planning starts as soon as the matches say there is a valid one to plan (none: nothing to plan)
    let matched!: (modes: GraspMode[] | null) => void;
    const matches = new Promise<GraspMode[] | null>((resolve) => (matched = resolve));
    const stored = this.partDrawn.then(async (): Promise<StoredPlan> => {
      const [plan, saved] = await this.readPlan(partIri, gripperIri);
      if (plan.size || token !== this.token || !this.summary()?.annotated) return { plan, saved, fresh: false };
      if (!(await matches)?.some((m) => m.valid) || token !== this.token) return { plan, saved, fresh: false };
      await this.runPlan(partIri, gripperIri, token);
      const [again, savedAgain] = await this.readPlan(partIri, gripperIri);
      return { plan: again, saved: savedAgain, fresh: true };
    });
    stored.catch(() => undefined);
    // the poses of the saved or best mode, before the matches are done
    void stored.then(({ plan, saved }) => {
      const first = saved?.mode ?? [...plan.values()].find((m) => m.rank === 1 && m.valid && m.poseCount > 0)?.iri;
      if (first && token === this.token) this.posesOf(first).catch(() => undefined);
    }, () => undefined);
    void this.partDrawn.then(() => {
      if (token !== this.token) return;
      void this.planner.gripperLinks(gripperIri).then((links) => {
        if (token !== this.token) return;
        this.links.set(links);
        this.scene.set(new GraspScene(links.links));
      }, (e) => token === this.token && this.geometryError.set(e));
      void this.planner.fingerJoints(gripperIri).then((j) => token === this.token && this.joints.set(j),
        (e) => token === this.token && this.geometryError.set(e));
      void this.planner.arm(gripperIri).then((arm) => {
        if (token !== this.token) return;
        this.arm.set(arm);
        this.armScene.set(arm ? new ArmScene(arm) : null);
      }, (e) => token === this.token && this.armError.set(e));
    });
    try {
      this.planStep.set('Loading the gripper\'s capabilities');
      const info = await this.planner.gripper(gripperIri);
      if (token !== this.token) return;
      this.gripperInfo.set(info);
      const found = this.planner.plan(partIri, gripperIri, (s) => token === this.token && this.planStep.set(s));
      found.then(matched, () => matched(null));
      const modes = await found;
      if (token !== this.token) return;
      this.modes.set(modes);
      await this.loadPlan(partIri, gripperIri, token, modes, false, stored);
    } catch (e) {
      if (token === this.token) this.planError.set(e);
    } finally {
      if (token === this.token) this.planStep.set(null);
    }
  }

  /**
   * The stored plan of the pair (modes.rq) and the saved grasp; plan.ru when there is none or
   * it no longer fits the matches (a noGrasp change drops it: the part is planned again).
   */
  private async loadPlan(partIri: string, gripperIri: string, token: number, modes: GraspMode[], force: boolean,
    asked?: Promise<StoredPlan>): Promise<void> {
    if (!modes.some((m) => m.valid)) {
      // nothing to plan: no valid match (the list says why of each); plan.ru would only spend the store's time
      this.planned.set(new Map());
      return;
    }
    this.posePlanError.set(null);
    this.planKept.set(false);
    // what stays on screen when planning again fails: plan.ru is one update, so a failed or timed-out
    // run changes nothing in the store, and a plan that was current still is
    let current: { stored: Map<string, PlannedMode>; saved: SavedGrasp | null } | null = null;
    try {
      this.planStep.set('Loading the planned grasp poses');
      let { plan: stored, saved, fresh } = await (asked ?? this.readPlan(partIri, gripperIri).then(([plan, s]) => ({ plan, saved: s, fresh: false })));
      if (token !== this.token) return;
      const placement = this.placement();
      const otherPlacement = !fresh && stored.size > 0 && !plannedFor(stored, placement?.iri);
      if (force || otherPlacement || (!fresh && !planIsCurrent(modes, stored))) {
        if (otherPlacement && !force) {
          this.planNotice.set(`The stored poses were planned for the part resting another way; they were planned again for it ${restingText(placement?.iri, this.placements())}.`);
        } else if (stored.size && !force) {
          this.planNotice.set('The stored poses were planned before the part\'s conditions or noGrasp faces changed; they were planned again.');
        }
        if (!otherPlacement && stored.size && planIsCurrent(modes, stored)) current = { stored, saved };
        await this.partDrawn;
        if (token !== this.token) return;
        await this.runPlan(partIri, gripperIri, token);
        current = null;
        if (token !== this.token) return;
        this.planStep.set('Loading the planned grasp poses');
        [stored, saved] = await this.readPlan(partIri, gripperIri);
        if (token !== this.token) return;
      }
      this.saved.set(saved);
      this.planned.set(stored);
    } catch (e) {
      if (token === this.token) {
        this.posePlanError.set(e);
        this.planKept.set(!!current);
        this.saved.set(current?.saved ?? this.saved());
        this.planned.set(current?.stored ?? new Map());
      }
    }
  }

  /**
   * plan.ru for the pair (seconds of store CPU: progress shows while it runs, with the time it has taken so far).
   * A store whose planner is full of other operators' plans answers 503 with when to try again; that is
   * waiting, not failing: the progress says so and the plan is sent again then, a few times.
   */
  private async runPlan(partIri: string, gripperIri: string, token: number): Promise<void> {
    this.planningSince.set(Date.now());
    this.clock.set(Date.now());
    this.planning.set(true);
    try {
      performance.mark('planner-plan-start');
      for (let attempt = 1; ; attempt++) {
        try {
          await this.planner.planPoses(partIri, gripperIri);
          break;
        } catch (e) {
          if (!(e instanceof KbError) || e.retryAfter === undefined || attempt > BUSY_RETRIES || token !== this.token) throw e;
          this.planWaiting.set(e.retryAfter);
          await new Promise((r) => setTimeout(r, e.retryAfter! * 1000));
          if (token !== this.token) return;
        } finally {
          if (token === this.token) this.planWaiting.set(null);
        }
      }
      performance.mark('planner-plan-end');
    } finally {
      if (token === this.token) this.planning.set(false);
    }
    if (token !== this.token) return;
    this.poseCache.clear();
    this.modePoses.set(null);
    this.forgetArmAt();
  }

  private readPlan(partIri: string, gripperIri: string): Promise<[Map<string, PlannedMode>, SavedGrasp | null]> {
    return Promise.all([this.planner.storedPlan(partIri, gripperIri), this.planner.savedGrasp(partIri, gripperIri)]);
  }

  /** "Plan again": plan.ru for the pair, replacing its stored poses (the saved grasp stays). */
  protected async replan(): Promise<void> {
    const modes = this.modes(), gripperIri = this.gripper();
    if (!modes || !gripperIri || this.planStep() || this.planning()) return;
    const token = this.token;
    this.planNotice.set(null);
    try {
      await this.loadPlan(this.id(), gripperIri, token, modes, true);
    } finally {
      if (token === this.token) this.planStep.set(null);
    }
  }

  /** parts/materials.rq and the part's material (the choice needs both; not needed for the first frame). */
  private async loadMaterial(partIri: string): Promise<void> {
    try {
      const [materials, material] = await Promise.all([this.materialsService.materials(), this.materialsService.material(partIri)]);
      if (partIri !== this.id()) return;
      this.materials.set(materials);
      this.material.set(material);
    } catch (e) {
      if (partIri === this.id()) this.factsError.set(e);
    }
  }

  /** parts/pick-location.rq: where the part stands (not needed for the first frame). */
  private async loadPickLocation(partIri: string): Promise<void> {
    try {
      const at = await this.pickLocations.pickLocation(partIri);
      if (partIri === this.id()) this.pickLocation.set(at);
    } catch (e) {
      if (partIri === this.id()) this.factsError.set(e);
    }
  }

  /**
   * "Stands at … Move": parts/set-pick-location.ru; a real move drops the part's plans (the arm's
   * reach depends on where the part is), so it is planned again with the gripper shown: the store
   * then says which grasps the arm can no longer reach.
   */
  protected async movePart(x: string, y: string, turn: string): Promise<void> {
    const partIri = this.id(), before = this.pickLocation();
    const typed = readPickLocation(x, y, turn);
    if ('problem' in typed) {
      this.pickProblem.set(typed.problem);
      return;
    }
    this.pickProblem.set(null);
    if (!before || samePickLocation(typed.at, before) || this.factsLocked()) return;
    if (!(await this.changeFact('pickLocation', async () => {
      await this.pickLocations.setPickLocation(partIri, typed.at);
      const after = await this.pickLocations.pickLocation(partIri);
      if (partIri !== this.id()) return;
      this.forgetPlan();
      this.pickLocation.set(after);
    }))) return;
    await this.planAgain(`Planned again for the part standing at ${pickLocationText(this.pickLocation() ?? typed.at)}.`);
  }

  /** "Export for the robot": the server's /export/grasps for the pair, saved as a file (the server's reason shown when it fails). */
  protected async exportForRobot(): Promise<void> {
    const gripperIri = this.gripper();
    if (!gripperIri || this.exporting()) return;
    this.exporting.set(true);
    this.exportError.set(null);
    try {
      this.robotExport.save(await this.robotExport.grasps(this.id(), gripperIri, this.exportFormat()));
    } catch (e) {
      this.exportError.set(e);
    } finally {
      this.exporting.set(false);
    }
  }

  /** A face of the part clicked in the view: offer to rest the part on it ("Place on Face 4"). Gripper links are no faces to rest on. */
  protected faceClicked(pick: FacePick): void {
    if (pick.object.objectIri !== this.id() || !this.placements().length) return;
    this.clickedFace.set({ face: pick.face.iri, name: faceLabel([pick.face.iri]), placement: placementOnFace(this.placements(), pick.face.iri) });
  }

  /**
   * "Rests on": planning/choose-placement.ru, which drops the part's plans (made for the old
   * placement); the part is drawn on its new face and planned again with the gripper shown.
   */
  protected async choosePlacement(placementIri: string): Promise<void> {
    const partIri = this.id();
    if (!placementIri || placementIri === this.placement()?.iri || this.factsLocked()) return;
    this.clickedFace.set(null);
    if (!(await this.changeFact('placement', async () => {
      await this.planner.choosePlacement(partIri, placementIri);
      const placements = await this.planner.placements(partIri);
      if (partIri !== this.id()) return;
      this.forgetPlan();
      this.placements.set(placements);
      // the part turns onto another face: frame it where it now lies (the view itself reframes only new objects)
      untracked(() => this.objects());
      this.viewer()?.fit();
    }))) return;
    await this.planAgain(`Planned again for the part ${restingText(this.placement()?.iri, this.placements())}.`);
  }

  /**
   * "Material": parts/set-material.ru; a real change drops the part's plans (a heavier part may
   * slip from a grip that held it), so it is planned again with the gripper shown: the store then
   * says which grips cannot carry its weight.
   */
  protected async chooseMaterial(materialIri: string): Promise<void> {
    const partIri = this.id(), before = this.material();
    if (!materialIri || !before || materialIri === before.material || this.factsLocked()) return;
    if (!(await this.changeFact('material', async () => {
      await this.materialsService.setMaterial(partIri, materialIri);
      const after = await this.materialsService.material(partIri);
      if (partIri !== this.id()) return;
      this.forgetPlan();
      this.material.set(after);
    }))) return;
    const label = this.materials().find((m) => m.iri === materialIri)?.label ?? localName(materialIri);
    await this.planAgain(`Planned again for the part made of ${label}.`);
  }

  /** Runs a change of the part's facts (one at a time); false when it failed (the error shows) or the part changed. */
  private async changeFact(what: 'placement' | 'material' | 'pickLocation', change: () => Promise<void>): Promise<boolean> {
    const partIri = this.id();
    this.changing.set(what);
    this.factsError.set(null);
    try {
      await change();
      return partIri === this.id();
    } catch (e) {
      if (partIri === this.id()) this.factsError.set(e);
      return false;
    } finally {
      this.changing.set(null);
    }
  }

  /** The store dropped the part's plans: nothing planned is shown until it is planned again. */
  private forgetPlan(): void {
    this.planned.set(null);
    this.modePoses.set(null);
    this.poseCache.clear();
    this.forgetArmAt();
    this.planNotice.set(null);
  }

  private armToken = 0;
  private readonly armCache = new Map<string, Promise<ArmAtPose | null>>();

  /** pose-in-workcell.rq and configurations.rq for the pose shown (asked once per pose and plan). */
  private async loadArmAt(poseIri: string | undefined): Promise<void> {
    const token = ++this.armToken;
    if (!poseIri) return;
    let loading = this.armCache.get(poseIri);
    if (!loading) {
      loading = this.planner.armAtPose(poseIri);
      this.armCache.set(poseIri, loading);
      loading.catch(() => this.armCache.delete(poseIri));
    }
    try {
      const at = await loading;
      if (token === this.armToken) this.armAt.set(at);
    } catch (e) {
      if (token === this.armToken) this.armError.set(e);
    }
  }

  /** A plan made again keeps its pose IRIs but not their arm values (another pick location): read them again. */
  private forgetArmAt(): void {
    this.armToken++;
    this.armCache.clear();
    this.armAt.set(null);
  }

  /** "Show the whole arm": the view frames the arm and the part (until "Fit to view"). */
  protected showWholeArm(): void {
    this.viewer()?.fitAll();
  }

  /** plan.ru for the part with the gripper shown (other grippers plan when chosen: their plans are gone too). */
  private async planAgain(notice: string): Promise<void> {
    const gripperIri = this.gripper(), modes = this.modes();
    if (!gripperIri) return;
    if (!modes) {
      // still matching: start over, the stored plan it reads is gone, so it plans
      await this.loadGripper(this.id(), gripperIri);
      return;
    }
    const token = this.token;
    try {
      await this.loadPlan(this.id(), gripperIri, token, modes, true);
      if (token === this.token && !this.posePlanError()) this.planNotice.set(notice);
    } finally {
      if (token === this.token) this.planStep.set(null);
    }
  }

  private poseToken = 0;
  private async loadPoses(plan: PlannedMode | undefined): Promise<void> {
    const token = ++this.poseToken;
    this.posesError.set(null);
    if (!plan || !plan.valid || plan.poseCount === 0) return;
    if (this.modePoses()?.mode === plan.iri) return;
    try {
      const loaded = await this.posesOf(plan.iri);
      if (token === this.poseToken) this.modePoses.set({ mode: plan.iri, ...loaded });
    } catch (e) {
      if (token === this.poseToken) this.posesError.set(e);
    }
  }

  private posesOf(modeIri: string): Promise<Omit<ModePoses, 'mode'>> {
    let loading = this.poseCache.get(modeIri);
    if (!loading) {
      loading = this.planner.poses(modeIri);
      this.poseCache.set(modeIri, loading);
      loading.catch(() => this.poseCache.delete(modeIri));
    }
    return loading;
  }

  /** Each choice is a history entry: Back undoes it, a deep link restores it. */
  private setQuery(params: Record<string, string | null>, replaceUrl = false): void {
    void this.router.navigate([], { queryParams: params, queryParamsHandling: 'merge', replaceUrl });
  }

  protected chooseGripper(iri: string): void {
    this.setQuery({ gripper: iri || null, match: null, pose: null });
  }

  protected setView(view: 'category' | 'score'): void {
    this.setQuery({ view: view === 'score' ? 'score' : null });
  }

  protected toggleInvalid(): void {
    this.setQuery({ invalid: this.showInvalid() ? null : '1' });
  }

  protected select(m: GraspMode): void {
    this.setQuery({ match: m.key, pose: null });
  }

  /** Next / previous pose: in the URL (a reload or link shows the same pose), without a history entry per step. */
  protected stepPose(delta: number): void {
    const poses = this.poses(), m = this.selected();
    if (!poses?.length || !m) return;
    const next = poses[Math.min(poses.length - 1, Math.max(0, this.poseIndex() + delta))];
    this.setQuery({ match: m.key, pose: String(next.rank) }, true);
  }

  protected async saveGrasp(): Promise<void> {
    const pose = this.currentPose(), gripperIri = this.gripper(), m = this.selected();
    if (!pose || !gripperIri || !m || this.busy()) return;
    await this.changeSaved('saving', () => this.planner.saveGrasp(this.id(), gripperIri, pose.iri));
    // the URL names the saved pose too: a reload shows it even before the saved grasp is read
    if (!this.saveError()) this.setQuery({ match: m.key, pose: String(pose.rank) }, true);
  }

  protected async clearGrasp(): Promise<void> {
    const gripperIri = this.gripper();
    if (!gripperIri || this.busy()) return;
    await this.changeSaved('clearing', () => this.planner.clearGrasp(this.id(), gripperIri));
  }

  private async changeSaved(what: 'saving' | 'clearing', change: () => Promise<void>): Promise<void> {
    const token = this.token, gripperIri = this.gripper()!;
    this.busy.set(what);
    this.saveError.set(null);
    try {
      await change();
      const saved = await this.planner.savedGrasp(this.id(), gripperIri);
      if (token === this.token) this.saved.set(saved);
    } catch (e) {
      if (token === this.token) this.saveError.set(e);
    } finally {
      this.busy.set(null);
    }
  }

  protected capTitle(iri: string): string {
    return this.gripperInfo()?.capabilities.find((c) => c.iri === iri)?.title ?? localName(iri);
  }

  /** "left finger pad · right finger pad": the gripper's contact surfaces by name (their face numbers mean nothing to an operator). */
  protected fingerText(cap: Capability | undefined): string {
    return cap ? contactText(cap.capabilityClass, cap.fingers.keys()) : '';
  }

  protected capOf(m: GraspMode | null): Capability | undefined {
    return m ? this.gripperInfo()?.capabilities.find((c) => c.iri === m.capability) : undefined;
  }

  protected planOf(m: GraspMode): PlannedMode | undefined {
    return this.planned()?.get(m.key);
  }

  protected score(m: GraspMode): string {
    return m.score === undefined ? '—' : m.score.toFixed(2);
  }

  /**
   * What the match's number is (one number beside another without a name read as two
   * scores of one thing): the feasibility score of the match, not the score of a pose.
   */
  protected scoreTitle(m: GraspMode): string {
    if (m.score !== undefined) {
      return `Feasibility ${m.score.toFixed(2)}: how well the part's measure suits the gripper's range (1 = best). Each pose has its own pose score.`;
    }
    return m.valid ? 'No feasibility score: this capability names no method to score how well the part suits it' : 'Invalid: not scored';
  }
}
