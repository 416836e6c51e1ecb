import { ChangeDetectionStrategy, Component, computed, effect, inject, input, signal, untracked } from '@angular/core';
import { NgTemplateOutlet } from '@angular/common';
import { Router, RouterLink } from '@angular/router';
import { Box3, Group, Object3D, Vector3 } from 'three';
import { BrepObject } from '../brep/brep-owl-loader';
import { BrepService } from '../brep/brep.service';
import { FaceHighlight, LegendEntry, PartViewerComponent } from '../part-viewer/part-viewer.component';
import { PartSummary, PartsService } from '../parts/parts.service';
import { faceLabel, faceName, humanize, paramText } from '../shared/conditions';
import { StoreErrorComponent } from '../shared/store-error.component';
import { localName } from '../sparql/sparql-text';
import { GraspPlannerService, GripperSummary } from './grasp-planner.service';
import { Capability, GraspMode, GripperInfo, rangeText, statusLine } from './planning';

export const MATCH_COLOR = '#f97316';
const NO_GRASP = '#d62828';

@Component({
  selector: 'app-grasp-planner',
  imports: [PartViewerComponent, RouterLink, NgTemplateOutlet, StoreErrorComponent],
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

  private readonly planner = inject(GraspPlannerService);
  private readonly brep = inject(BrepService);
  private readonly partsService = inject(PartsService);
  private readonly router = inject(Router);

  protected readonly grippers = signal<GripperSummary[]>([]);
  protected readonly grippersError = signal<unknown>(null);
  protected readonly part = signal<BrepObject | null>(null);
  protected readonly summary = signal<PartSummary | null>(null);
  protected readonly notFound = signal(false);
  protected readonly gripperGroup = signal<Group | null>(null);
  protected readonly partError = signal<unknown>(null);
  protected readonly gripperInfo = signal<GripperInfo | null>(null);
  protected readonly modes = signal<GraspMode[] | null>(null);
  protected readonly planStep = signal<string | null>(null);
  protected readonly planError = signal<unknown>(null);
  protected readonly geometryError = signal<unknown>(null);
  protected readonly partName = computed(() => this.summary()?.label ?? (this.notFound() ? 'Part not found' : '…'));
  /** bumped when the gripper was moved beside the part, so the view refits */
  private readonly layout = signal(0);

  protected readonly byScore = computed(() => this.view() === 'score');
  protected readonly showInvalid = computed(() => this.invalid() === '1');
  protected readonly status = computed(() => (this.modes() ? statusLine(this.modes()!) : ''));
  protected readonly visibleModes = computed(() => (this.modes() ?? []).filter((m) => m.valid || this.showInvalid()));
  /** the selected match: from the URL, else the best one */
  protected readonly selected = computed<GraspMode | null>(() => {
    const modes = this.modes();
    if (!modes?.length) return null;
    const key = this.match();
    return modes.find((m) => m.key === key) ?? (modes[0].valid ? modes[0] : null);
  });
  protected readonly categories = computed(() => {
    const info = this.gripperInfo();
    if (!info) return [];
    return info.capabilities.map((cap) => ({
      cap, modes: this.visibleModes().filter((m) => m.capability === cap.iri),
    }));
  });
  protected readonly objects = computed<Object3D[]>(() => {
    const part = this.part();
    const gripper = this.gripperGroup();
    this.layout();
    return [part, gripper].filter((o): o is NonNullable<typeof o> => !!o);
  });
  protected readonly highlights = computed<FaceHighlight[]>(() => {
    const m = this.selected();
    const noGrasp = new Set(this.part()?.faces.filter((f) => f.noGrasp).map((f) => f.iri) ?? []);
    const out: FaceHighlight[] = [{ faces: [...noGrasp], color: NO_GRASP }];
    if (m) {
      const cap = this.gripperInfo()?.capabilities.find((c) => c.iri === m.capability);
      // the face to grip in the match colour; a noGrasp face of an invalid match stays red, outlined: the reason shows
      out.push({ faces: [...m.faces.filter((f) => !noGrasp.has(f)), ...(cap?.faces ?? [])], color: MATCH_COLOR });
      out.push({ faces: m.faces.filter((f) => noGrasp.has(f)), color: MATCH_COLOR, style: 'outline' });
    }
    return out;
  });
  protected readonly focusFaces = computed(() => this.selected()?.faces ?? []);
  protected readonly legend = computed<LegendEntry[]>(() => [
    { label: 'selected match (part and fingers)', color: MATCH_COLOR },
    { label: 'noGrasp face', color: NO_GRASP },
    ...(this.selected() && !this.selected()!.valid ? [{ label: 'noGrasp face of the selected match', color: MATCH_COLOR, outline: true }] : []),
  ]);
  protected readonly rangeText = rangeText;
  protected readonly faceName = faceName;
  protected readonly localName = localName;
  protected readonly faceLabel = faceLabel;
  protected readonly paramText = paramText;
  protected readonly humanize = humanize;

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
    const shape = this.brep.load(partIri);
    shape.catch(() => undefined);
    try {
      const s = await this.partsService.summary(partIri);
      if (partIri !== this.id()) return;
      if (!s) {
        this.notFound.set(true);
        return;
      }
      this.summary.set(s);
      const part = await shape;
      part.label = s.label;
      this.part.set(part);
      this.placeGripper();
    } catch (e) {
      if (partIri === this.id()) this.partError.set(e);
    }
  }

  private token = 0;
  private async loadGripper(partIri: string, gripperIri: string | undefined): Promise<void> {
    const token = ++this.token;
    this.gripperInfo.set(null);
    this.modes.set(null);
    this.planError.set(null);
    this.geometryError.set(null);
    this.gripperGroup.set(null);
    if (!gripperIri) return;
    // capabilities first, then the matches fill in; the geometry loads alongside
    void this.planner.gripperGeometry(gripperIri).then((g) => {
      if (token !== this.token) return;
      this.gripperGroup.set(g);
      this.placeGripper();
    }, (e) => token === this.token && this.geometryError.set(e));
    try {
      this.planStep.set('Loading the gripper\'s capabilities');
      const info = await this.planner.gripper(gripperIri);
      if (token !== this.token) return;
      this.gripperInfo.set(info);
      const modes = await this.planner.plan(partIri, gripperIri, (s) => token === this.token && this.planStep.set(s));
      if (token !== this.token) return;
      this.modes.set(modes);
    } catch (e) {
      if (token === this.token) this.planError.set(e);
    } finally {
      if (token === this.token) this.planStep.set(null);
    }
  }

  /** Puts the gripper beside the part (+x), bottoms and centres aligned. */
  private placeGripper(): void {
    const part = this.part(), gripper = this.gripperGroup();
    if (!part || !gripper) return;
    gripper.position.set(0, 0, 0);
    gripper.updateMatrixWorld(true);
    const pb = new Box3().setFromObject(part), gb = new Box3().setFromObject(gripper);
    if (pb.isEmpty() || gb.isEmpty()) return;
    const ps = pb.getSize(new Vector3()), gc = gb.getCenter(new Vector3()), pc = pb.getCenter(new Vector3());
    const gap = Math.max(ps.x, ps.y, ps.z) * 0.4 + 10;
    gripper.position.set(pb.max.x + gap - gb.min.x, pc.y - gc.y, pc.z - gc.z);
    gripper.updateMatrixWorld(true);
    this.layout.update((n) => n + 1);
  }

  /** Each choice is a history entry: Back undoes it, a deep link restores it. */
  private setQuery(params: Record<string, string | null>): void {
    void this.router.navigate([], { queryParams: params, queryParamsHandling: 'merge' });
  }

  protected chooseGripper(iri: string): void {
    this.setQuery({ gripper: iri || null, match: null });
  }

  protected setView(view: 'category' | 'score'): void {
    this.setQuery({ view: view === 'score' ? 'score' : null });
  }

  protected toggleInvalid(): void {
    this.setQuery({ invalid: this.showInvalid() ? null : '1' });
  }

  protected select(m: GraspMode): void {
    this.setQuery({ match: m.key });
  }

  protected capTitle(iri: string): string {
    return this.gripperInfo()?.capabilities.find((c) => c.iri === iri)?.title ?? localName(iri);
  }

  protected fingerText(cap: Capability | undefined): string {
    if (!cap) return '';
    return [...cap.fingers].map(([finger, faces]) => `${localName(finger).replace(/^.*_/, '')}: ${faces.map(faceName).join(', ')}`).join(' · ');
  }

  protected capOf(m: GraspMode): Capability | undefined {
    return this.gripperInfo()?.capabilities.find((c) => c.iri === m.capability);
  }

  protected score(m: GraspMode): string {
    return m.score === undefined ? (m.valid ? 'no score' : '—') : m.score.toFixed(2);
  }
}
