import {
  ChangeDetectionStrategy, Component, ElementRef, OnDestroy, afterNextRender, computed, effect, input, output, signal,
  untracked, viewChild,
} from '@angular/core';
import {
  AxesHelper, BufferGeometry, Color, Mesh, Object3D, PerspectiveCamera, Raycaster, Scene, Sphere, Vector2, Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { acceleratedRaycast, computeBoundsTree, disposeBoundsTree } from 'three-mesh-bvh';
import { BrepFace, BrepMaterials, BrepObject, faceDisplayName, surfaceWord } from '../brep/brep-owl-loader';
import { STANDARD_VIEWS, StandardView, fitDistance, framedBox } from './framing';
import { acquireRenderer, addLights, releaseRenderer, sizeRenderer } from './render-surface';

BufferGeometry.prototype.computeBoundsTree = computeBoundsTree;
BufferGeometry.prototype.disposeBoundsTree = disposeBoundsTree;
Mesh.prototype.raycast = acceleratedRaycast;

/** Faces to paint in one colour (face IRIs of any object in the view); `outline` draws their boundary instead. */
export interface FaceHighlight {
  faces: readonly string[];
  color: string;
  style?: 'fill' | 'outline';
}
export interface LegendEntry {
  label: string;
  color: string;
  /** drawn as an outline swatch */
  outline?: boolean;
}
export interface FacePick {
  object: BrepObject;
  face: BrepFace;
}

export const HOVER_COLOR = '#ffd54a';

const ORBIT_STEP = Math.PI / 12;
const ZOOM_STEP = 0.8;

/**
 * The reusable 3D view: orbit controls (mouse, touch, and keys on the focused view), fit to
 * view, standard views, x-ray, an axis gizmo with labels, a legend. Hover highlights and names
 * the face under the cursor (three-mesh-bvh raycast on an indirect BVH, so triangle indices
 * still map to faces), click selects. The camera moves only when the operator moves it, a new
 * part arrives, or "Fit to view"/a standard view/"Show selected" is asked for: highlights never
 * reframe.
 */
@Component({
  selector: 'app-part-viewer',
  changeDetection: ChangeDetectionStrategy.OnPush,
  templateUrl: './part-viewer.component.html',
  styleUrl: './part-viewer.component.css',
})
export class PartViewerComponent implements OnDestroy {
  /** Objects to show; BrepObjects anywhere below them take part in hover and highlights. */
  readonly objects = input<Object3D[]>([]);
  readonly highlights = input<FaceHighlight[]>([]);
  readonly legend = input<LegendEntry[]>([]);
  readonly interactive = input(true);
  readonly label = input('3D view');
  /** a face singled out from outside the view (a name hovered in a list): painted and named like the hovered face */
  readonly spotlight = input<string | null>(null);
  /** the faces of the selected condition or match: "Show selected" turns the view to them when they are out of sight */
  readonly focus = input<readonly string[]>([]);
  /**
   * Where the camera should look from (from the target towards the camera, the view's frame): a new
   * direction turns and frames the view when the objects are shown (the Grasp Planner at a pose:
   * across the jaws); the same one again leaves the operator's camera as it is.
   */
  readonly viewFrom = input<readonly number[] | null>(null);
  readonly faceHover = output<FacePick | null>();
  readonly faceClick = output<FacePick>();

  protected readonly hovered = signal<FacePick | null>(null);
  protected readonly spotlit = computed<FacePick | null>(() => {
    const iri = this.spotlight();
    if (!iri) return null;
    this.objects();
    for (const object of this.brepObjects()) {
      const i = object.faceIndex(iri);
      if (i !== undefined) return { object, face: object.faces[i] };
    }
    return null;
  });
  protected readonly named = computed(() => this.spotlit() ?? this.hovered());
  protected readonly webglError = signal<string | null>(null);
  protected readonly xray = signal(false);
  /** the legend unfolded (a phone starts with it folded: it covered a third of the view) */
  protected readonly legendOpen = signal(typeof window === 'undefined' || window.innerWidth >= 600);
  protected readonly focusHidden = signal(false);
  protected readonly manyObjects = signal(false);
  protected readonly fullLegend = computed<LegendEntry[]>(() => this.interactive()
    ? [...this.legend(), { label: 'under the cursor', color: HOVER_COLOR }] : this.legend());
  protected readonly keysHintId = `viewer-keys-${Math.random().toString(36).slice(2, 8)}`;
  protected readonly faceName = faceDisplayName;
  protected readonly surfaceWord = surfaceWord;
  private readonly host = viewChild.required<ElementRef<HTMLDivElement>>('host');
  private readonly labels = viewChild.required<ElementRef<HTMLDivElement>>('axisLabels');

  private renderer?: WebGLRenderer;
  private canvas?: HTMLCanvasElement;
  private readonly scene = new Scene();
  private readonly camera = new PerspectiveCamera(40, 1, 0.1, 100000);
  private controls?: OrbitControls;
  private readonly content = new Object3D();
  private readonly gizmoScene = new Scene();
  private readonly gizmoCamera = new PerspectiveCamera(40, 1, 0.1, 100);
  private readonly raycaster = new Raycaster();
  private resize?: ResizeObserver;
  private frame = 0;
  private down?: { x: number; y: number };
  private pointer?: { x: number; y: number };
  private dragging = false;
  /** the last fit framed the unframed objects too (fitAll) */
  private everything = false;
  /** the viewFrom direction the camera was last turned to */
  private viewApplied: readonly number[] | null = null;
  /** the camera still shows the framing of the last fit (so a resize may refit) */
  private fitted = true;
  private cameraMoved = true;
  private readonly listeners: [keyof HTMLElementEventMap, (e: never) => void][] = [];
  /** set once the first frame with content has been drawn (benchmarks read it) */
  firstFrameAt = 0;

  constructor() {
    this.scene.background = new Color('#f4f6f9');
    this.camera.up.set(0, 0, 1);
    this.scene.add(this.camera, this.content);
    addLights(this.scene, this.camera);
    this.gizmoCamera.up.set(0, 0, 1);
    this.gizmoScene.add(new AxesHelper(1));
    this.raycaster.firstHitOnly = true;

    // the store requests of the opening view go out first, then the view attaches its renderer
    afterNextRender(() => setTimeout(() => this.init()));
    effect(() => {
      const objects = this.objects();
      untracked(() => this.show(objects));
    });
    effect(() => {
      this.highlights();
      this.named();
      this.hovered();
      this.xray();
      untracked(() => this.paint());
    });
    effect(() => {
      this.focus();
      untracked(() => {
        this.cameraMoved = true;
        this.requestRender();
      });
    });
  }

  private init(): void {
    try {
      this.renderer = acquireRenderer();
    } catch (e) {
      this.webglError.set(`WebGL is not available in this browser: ${(e as Error).message}`);
      return;
    }
    const canvas = (this.canvas = this.renderer.domElement);
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'application');
    canvas.setAttribute('aria-label', `${this.label()}: 3D view`);
    canvas.setAttribute('aria-describedby', this.keysHintId);
    canvas.style.cursor = '';
    this.host().nativeElement.prepend(canvas);
    this.listen('pointermove', (e: PointerEvent) => this.onPointerMove(e));
    this.listen('pointerleave', (e: PointerEvent) => this.onPointerLeave(e));
    this.listen('pointerdown', (e: PointerEvent) => (this.down = { x: e.clientX, y: e.clientY }));
    this.listen('pointerup', (e: PointerEvent) => this.onPointerUp(e));
    this.listen('keydown', (e: KeyboardEvent) => this.onKey(e));
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => this.cameraChanged());
    this.controls.addEventListener('start', () => (this.dragging = true));
    this.controls.addEventListener('end', () => {
      this.dragging = false;
      this.cameraChanged();
    });
    this.resize = new ResizeObserver(() => this.onResize());
    this.resize.observe(this.host().nativeElement);
    this.onResize();
    this.frameView(STANDARD_VIEWS.iso);
  }

  private listen<K extends keyof HTMLElementEventMap>(type: K, handler: (e: HTMLElementEventMap[K]) => void): void {
    this.canvas!.addEventListener(type, handler as EventListener);
    this.listeners.push([type, handler as (e: never) => void]);
  }

  ngOnDestroy(): void {
    cancelAnimationFrame(this.frame);
    this.resize?.disconnect();
    this.controls?.dispose();
    for (const [type, handler] of this.listeners) this.canvas?.removeEventListener(type, handler as EventListener);
    // the view owns what it showed: free the buffers; the renderer (context, programs) goes back for the next view
    for (const o of this.brepObjects()) {
      o.mesh.geometry.disposeBoundsTree?.();
      o.disposeGeometry();
    }
    if (this.renderer) {
      this.renderer.renderLists.dispose();
      releaseRenderer(this.renderer);
    }
  }

  /** New objects reframe the view; the same objects again (moved, e.g. the gripper placed) only while it is still framed. */
  private show(objects: Object3D[]): void {
    if (objects.length) performance.mark('viewer-objects');
    const before = new Set(this.content.children);
    const kept = objects.filter((o) => before.has(o)).length;
    const changed = kept !== before.size || kept !== objects.length;
    this.content.clear();
    for (const o of objects) this.content.add(o);
    this.manyObjects.set(this.brepObjects().length > 1);
    this.paint();
    if (!this.controls) return; // init frames it
    if (changed) this.everything = false;
    const view = this.viewFrom();
    if (view && !sameDirection(view, this.viewApplied)) {
      this.viewApplied = view;
      this.frameView(new Vector3(view[0], view[1], view[2]));
      return;
    }
    if (!view) this.viewApplied = null;
    if (changed || this.fitted) this.frameView(kept ? this.viewDirection() : STANDARD_VIEWS.iso);
  }

  /** Puts the keyboard in the 3D view (its keys turn and zoom it), e.g. from a skip link. */
  focusCanvas(): void {
    this.canvas?.focus();
  }

  /** "Fit to view": the whole scene (but what is marked unframed), seen from where the camera is now. */
  fit(): void {
    this.everything = false;
    this.frameView(this.viewDirection());
  }

  /** Frames everything, the unframed objects too (the Grasp Planner's whole arm); it stays so until "Fit to view" or new objects. */
  fitAll(): void {
    this.everything = true;
    this.frameView(this.viewDirection());
  }

  /** A standard view (front, top, side, iso), framed. */
  standardView(view: StandardView): void {
    this.frameView(STANDARD_VIEWS[view]);
  }

  private viewDirection(): Vector3 {
    const d = this.camera.position.clone().sub(this.controls?.target ?? new Vector3());
    return d.lengthSq() > 0 ? d : STANDARD_VIEWS.iso.clone();
  }

  /** Frames the bounding sphere for both aspect ratios: it touches the narrower of the two fields of view. */
  private frameView(direction: Vector3): void {
    const box = framedBox(this.content, this.everything);
    if (box.isEmpty()) {
      this.requestRender();
      return;
    }
    const sphere = box.getBoundingSphere(new Sphere());
    const distance = fitDistance(sphere.radius, this.camera.fov, this.camera.aspect);
    this.camera.position.copy(sphere.center).addScaledVector(direction.clone().normalize(), distance);
    this.camera.near = Math.max(distance / 1000, 0.01);
    this.camera.far = distance * 10 + sphere.radius * 4;
    this.camera.updateProjectionMatrix();
    this.camera.lookAt(sphere.center);
    if (this.controls) {
      this.controls.target.copy(sphere.center);
      this.controls.update();
    }
    this.fitted = true;
    this.cameraChanged(true);
  }

  protected toggleXray(): void {
    this.xray.update((x) => !x);
    const material = this.xray() ? BrepMaterials.shared.xray : BrepMaterials.shared.faces;
    for (const o of this.brepObjects()) o.mesh.material = material;
    this.cameraChanged(true);
  }

  /** Turns the camera (around the same target, same distance) to look at the focused faces from outside. */
  protected showFocus(): void {
    const frames = this.focusFrames();
    if (!frames.length || !this.controls) return;
    let n = new Vector3();
    for (const f of frames) n.addScaledVector(f.normal, f.area);
    if (n.lengthSq() < 1e-12) {
      // the faces of a pair face opposite ways: look along them, from the side the camera is on
      const first = frames[0].normal;
      n = this.viewDirection().normalize().projectOnPlane(first);
      if (n.lengthSq() < 1e-6) n = new Vector3(0, 0, 1).projectOnPlane(first);
      if (n.lengthSq() < 1e-6) n = new Vector3(1, 0, 0).projectOnPlane(first);
    }
    n.normalize();
    // a three-quarter view of the face rather than straight on: tilt towards the iso view
    const tilt = STANDARD_VIEWS.iso.clone().normalize().projectOnPlane(n);
    const direction = n.clone().addScaledVector(tilt.lengthSq() > 1e-6 ? tilt.normalize() : tilt, 0.45).normalize();
    const distance = this.camera.position.distanceTo(this.controls.target);
    this.camera.position.copy(this.controls.target).addScaledVector(direction, distance);
    this.camera.lookAt(this.controls.target);
    this.controls.update();
    this.fitted = false;
    this.cameraChanged(true);
  }

  private focusFrames(): { center: Vector3; normal: Vector3; area: number; object: BrepObject; face: string }[] {
    const out = [];
    for (const face of this.focus()) {
      for (const object of this.brepObjects()) {
        const f = object.faceFrame(face);
        if (!f) continue;
        object.updateWorldMatrix(true, false);
        f.center.applyMatrix4(object.matrixWorld);
        f.normal.transformDirection(object.matrixWorld);
        out.push({ ...f, object, face });
      }
    }
    return out;
  }

  /**
   * True when no focused face can be seen: each one faces away or lies behind another face of its
   * own object (x-ray shows all). Other objects do not count: a gripper holding the part covers
   * the faces it grips, and turning the view would not uncover them.
   */
  private focusOutOfSight(): boolean {
    const frames = this.focusFrames();
    if (!frames.length || this.xray()) return false;
    const eye = this.camera.position;
    return !frames.some((f) => {
      const meshes = [f.object.mesh];
      if (!f.object.mesh.geometry.boundsTree) f.object.mesh.geometry.computeBoundsTree({ indirect: true });
      const toEye = eye.clone().sub(f.center);
      if (toEye.dot(f.normal) <= 0) return false; // seen from behind (the view shows both sides, but this is the inside)
      const distance = toEye.length();
      this.raycaster.set(eye, toEye.clone().negate().normalize());
      this.raycaster.far = distance + 1e-3 * Math.max(1, distance);
      const hit = this.raycaster.intersectObjects(meshes, false)[0];
      this.raycaster.far = Infinity;
      if (!hit || hit.faceIndex === undefined || hit.faceIndex === null) return true;
      const object = hit.object.userData['brep'] as BrepObject;
      return object.faceAtTriangle(hit.faceIndex)?.iri === f.face || hit.distance >= distance - 1e-3 * Math.max(1, distance);
    });
  }

  private brepObjects(): BrepObject[] {
    const out: BrepObject[] = [];
    this.content.traverse((o) => o instanceof BrepObject && out.push(o));
    return out;
  }

  private pickableMeshes(): Mesh[] {
    return this.brepObjects().map((o) => {
      if (!o.mesh.geometry.boundsTree) o.mesh.geometry.computeBoundsTree({ indirect: true });
      return o.mesh;
    });
  }

  /** Highlights first; the hovered face fills in the hover colour where nothing else is shown, else it is outlined. */
  private paint(): void {
    const objects = this.brepObjects();
    for (const o of objects) o.resetColors();
    const shown = new Set<string>();
    for (const h of this.highlights()) {
      const color = new Color(h.color);
      for (const face of h.faces) {
        for (const o of objects) {
          if (h.style === 'outline' ? o.setFaceOutline(face, color) : o.setFaceColor(face, color)) shown.add(face);
        }
      }
    }
    const hover = new Color(HOVER_COLOR);
    const spot = this.spotlit();
    if (spot) {
      spot.object.setFaceColor(spot.face.iri, hover);
      spot.object.setFaceOutline(spot.face.iri, new Color('#1c2430'));
    }
    const h = this.hovered();
    if (h && h.face.iri !== spot?.face.iri) {
      if (shown.has(h.face.iri)) h.object.setFaceOutline(h.face.iri, hover);
      else h.object.setFaceColor(h.face.iri, hover);
    }
    this.requestRender();
  }

  private onResize(): void {
    const el = this.host().nativeElement;
    const w = Math.max(el.clientWidth, 1), h = Math.max(el.clientHeight, 1);
    if (this.renderer) sizeRenderer(this.renderer, w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    if (this.fitted && this.controls) this.frameView(this.viewDirection());
    else this.cameraChanged(true);
  }

  /** The camera moved: redraw, then name the face now under the (resting) cursor and check the focus. */
  private cameraChanged(programmatic = false): void {
    if (!programmatic && this.dragging) this.fitted = false;
    this.cameraMoved = true;
    this.requestRender();
  }

  requestRender(): void {
    if (!this.renderer || this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  private render(): void {
    if (!this.firstFrameAt && this.content.children.length) performance.mark('viewer-first-render-start');
    const r = this.renderer!;
    const size = r.getSize(new Vector2());
    r.setViewport(0, 0, size.x, size.y);
    r.setScissorTest(false);
    r.clear();
    r.render(this.scene, this.camera);
    // axis gizmo in the lower left corner, turning with the camera, labelled by the HTML spans over it
    const g = Math.min(96, size.x / 4);
    const dir = this.camera.position.clone().sub(this.controls?.target ?? new Vector3()).normalize();
    this.gizmoCamera.position.copy(dir.multiplyScalar(3.2));
    this.gizmoCamera.lookAt(0, 0, 0);
    r.setViewport(8, 8, g, g);
    r.setScissor(8, 8, g, g);
    r.setScissorTest(true);
    r.clearDepth();
    r.render(this.gizmoScene, this.gizmoCamera);
    r.setScissorTest(false);
    this.placeAxisLabels(size.y, g);
    const host = this.host().nativeElement;
    const p = this.camera.position, t = this.controls?.target ?? new Vector3();
    host.dataset['camera'] = `${p.x.toFixed(1)} ${p.y.toFixed(1)} ${p.z.toFixed(1)}`;
    host.dataset['target'] = `${t.x.toFixed(1)} ${t.y.toFixed(1)} ${t.z.toFixed(1)}`;
    if (!this.firstFrameAt && this.content.children.length) {
      this.firstFrameAt = performance.now();
      performance.mark('viewer-first-frame');
      host.dataset['rendered'] = 'true';
    }
    if (this.cameraMoved) {
      this.cameraMoved = false;
      // after a zoom, pan or orbit the face under the cursor is another one: name it, so the next click does what is shown
      if (this.pointer && !this.dragging) this.updateHover(this.pick(this.pointer.x, this.pointer.y));
      this.focusHidden.set(this.focusOutOfSight());
    }
  }

  private placeAxisLabels(height: number, g: number): void {
    const spans = this.labels().nativeElement.children;
    const axes = [new Vector3(1.25, 0, 0), new Vector3(0, 1.25, 0), new Vector3(0, 0, 1.25)];
    axes.forEach((a, i) => {
      const ndc = a.project(this.gizmoCamera);
      const span = spans[i] as HTMLElement | undefined;
      if (!span) return;
      span.style.left = `${8 + ((ndc.x + 1) / 2) * g}px`;
      span.style.top = `${height - 8 - ((ndc.y + 1) / 2) * g}px`;
    });
  }

  private pick(clientX: number, clientY: number): FacePick | null {
    const canvas = this.canvas!;
    const rect = canvas.getBoundingClientRect();
    if (clientX < rect.left || clientX > rect.right || clientY < rect.top || clientY > rect.bottom) return null;
    const ndc = new Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    const hit = this.raycaster.intersectObjects(this.pickableMeshes(), false)[0];
    if (!hit || hit.faceIndex === undefined || hit.faceIndex === null) return null;
    const object = hit.object.userData['brep'] as BrepObject;
    const face = object.faceAtTriangle(hit.faceIndex);
    return face ? { object, face } : null;
  }

  private updateHover(p: FacePick | null): void {
    if (!this.interactive()) p = null;
    if (this.canvas) this.canvas.style.cursor = p ? 'pointer' : '';
    if (p?.face.iri !== this.hovered()?.face.iri) {
      this.hovered.set(p);
      this.faceHover.emit(p);
    }
  }

  private onPointerMove(event: PointerEvent): void {
    this.pointer = { x: event.clientX, y: event.clientY };
    if (event.buttons) return;
    this.updateHover(this.pick(event.clientX, event.clientY));
  }

  private onPointerLeave(event: PointerEvent): void {
    // a finger lifted off the screen "leaves" right after its tap: the tapped face stays named (
    // on a phone the face a tap marked was not named, or another one was)
    if (event.pointerType === 'touch') return;
    this.pointer = undefined;
    this.updateHover(null);
  }

  private onPointerUp(event: PointerEvent): void {
    // a click, not the end of an orbit drag
    if (!this.interactive() || !this.down || Math.hypot(event.clientX - this.down.x, event.clientY - this.down.y) > 4) return;
    const p = this.pick(event.clientX, event.clientY);
    this.updateHover(p);
    if (p) this.faceClick.emit(p);
  }

  /** Keys on the focused view: arrows turn it, + and − zoom, 0 fits. */
  private onKey(event: KeyboardEvent): void {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    const turns: Record<string, [number, number]> = {
      ArrowLeft: [-ORBIT_STEP, 0], ArrowRight: [ORBIT_STEP, 0], ArrowUp: [0, -ORBIT_STEP], ArrowDown: [0, ORBIT_STEP],
    };
    if (turns[event.key]) this.orbit(...turns[event.key]);
    else if (event.key === '+' || event.key === '=') this.zoom(ZOOM_STEP);
    else if (event.key === '-' || event.key === '_') this.zoom(1 / ZOOM_STEP);
    else if (event.key === '0' || event.key === 'Home') this.fit();
    else return;
    event.preventDefault();
  }

  private orbit(azimuth: number, polar: number): void {
    if (!this.controls) return;
    const target = this.controls.target;
    const offset = this.camera.position.clone().sub(target);
    const r = offset.length();
    let theta = Math.atan2(offset.y, offset.x) + azimuth;
    let phi = Math.acos(Math.min(1, Math.max(-1, offset.z / r))) + polar;
    phi = Math.min(Math.PI - 1e-3, Math.max(1e-3, phi));
    theta = ((theta % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
    this.camera.position.set(target.x + r * Math.sin(phi) * Math.cos(theta), target.y + r * Math.sin(phi) * Math.sin(theta),
      target.z + r * Math.cos(phi));
    this.camera.lookAt(target);
    this.controls.update();
    this.fitted = false;
    this.cameraChanged(true);
  }

  private zoom(factor: number): void {
    if (!this.controls) return;
    const target = this.controls.target;
    this.camera.position.sub(target).multiplyScalar(factor).add(target);
    this.controls.update();
    this.fitted = false;
    this.cameraChanged(true);
  }
}


/** Two view directions alike (to a thousandth): the same pose's view recomputed is no new view. */
function sameDirection(a: readonly number[], b: readonly number[] | null): boolean {
  return !!b && a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) < 1e-3);
}
