import { Color, PerspectiveCamera, SRGBColorSpace, Scene, Sphere, WebGLRenderTarget, WebGLRenderer } from 'three';
import { BrepObject } from '../brep/brep-owl-loader';
import { STANDARD_VIEWS, fitDistance, framedBox } from './framing';
import { addLights, drawingPixelRatio } from './render-surface';

/** The light grey of the 3D views' background: a picture reads as the part seen in the view. */
const BACKGROUND = '#f4f6f9';
const FOV = 30;

/** No WebGL in this browser (or it is switched off): no picture can be drawn, now or later. */
export class WebGLUnavailable extends Error {}

/**
 * Small pictures of parts (the part library's thumbnails), drawn by ONE offscreen WebGL renderer
 * for all of them: a page gets about 16 WebGL contexts before the browser drops the oldest, and
 * creating one costs ~80 ms in software GL. It is made at the first picture and kept; each part is
 * drawn once from the views' isometric standard view into a small multisampled render target, read
 * back asynchronously (a fence, not a stall: reading a canvas back with toDataURL held the page for
 * 0.3-0.45 s in software GL, where the GPU's work is done at the read) and encoded as a PNG data URL;
 * its geometry's GPU buffers are freed right after the draw. The materials are the views' shared
 * ones (their programs are compiled once in this context and stay).
 */
export class ThumbnailRenderer {
  private static instance?: ThumbnailRenderer;
  private renderer?: WebGLRenderer;
  private target?: WebGLRenderTarget;
  /** why no renderer could be made: asked once, not for every part */
  private unavailable?: WebGLUnavailable;
  private readonly scene = new Scene();
  private readonly camera = new PerspectiveCamera(FOV, 1, 0.1, 1e6);
  /** the picture's width and height in pixels: its CSS size at the screen's pixel ratio (at most 2) */
  private readonly pixels: number;

  /** `size`: the picture's width and height in CSS pixels. */
  private constructor(size: number) {
    this.pixels = Math.round(size * drawingPixelRatio());
    this.scene.background = new Color(BACKGROUND);
    this.camera.up.set(0, 0, 1);
    this.scene.add(this.camera);
    addLights(this.scene, this.camera);
  }

  static shared(size: number): ThumbnailRenderer {
    return (ThumbnailRenderer.instance ??= new ThumbnailRenderer(size));
  }

  /** Makes the renderer (once); throws WebGLUnavailable where the browser has no WebGL, before anything is loaded for a picture. */
  ready(): WebGLRenderer {
    if (this.unavailable) throw this.unavailable;
    if (this.renderer) return this.renderer;
    // the context asked for here, so that a browser without WebGL says so quietly (three.js would log
    // errors); nothing is drawn on the canvas itself, only into the render target
    const canvas = document.createElement('canvas');
    const context = canvas.getContext('webgl2', { alpha: false, antialias: false, depth: false, stencil: false });
    if (!context) throw (this.unavailable = new WebGLUnavailable('WebGL is not available in this browser'));
    return (this.renderer = new WebGLRenderer({ canvas, context }));
  }

  /** The part as a PNG data URL; the object's geometry is disposed (it is of no further use). */
  async render(object: BrepObject): Promise<string> {
    const renderer = this.ready();
    if (renderer.getContext().isContextLost()) {
      // the browser took the context back (too many, or the GPU reset): the next picture gets a new one
      this.renderer = this.target = undefined;
      object.disposeGeometry();
      throw new Error('the WebGL context of the thumbnails was lost');
    }
    const n = this.pixels;
    // sRGB storage: the GPU encodes the colours as the screen shows them, as it does for a view's canvas
    const target = (this.target ??= new WebGLRenderTarget(n, n, { samples: 4, colorSpace: SRGBColorSpace }));
    this.scene.add(object);
    try {
      const sphere = framedBox(object).getBoundingSphere(new Sphere());
      const distance = fitDistance(Math.max(sphere.radius, 1e-3), FOV, 1);
      this.camera.position.copy(sphere.center).addScaledVector(STANDARD_VIEWS.iso.clone().normalize(), distance);
      this.camera.near = Math.max(distance / 1000, 0.01);
      this.camera.far = distance * 10 + sphere.radius * 4;
      this.camera.updateProjectionMatrix();
      this.camera.lookAt(sphere.center);
      renderer.setRenderTarget(target);
      renderer.render(this.scene, this.camera);
      renderer.setRenderTarget(null);
    } finally {
      this.scene.remove(object);
      // (GL frees buffers once the draw that uses them is done)
      object.disposeGeometry();
      renderer.renderLists.dispose();
    }
    const rgba = new Uint8Array(n * n * 4);
    await renderer.readRenderTargetPixelsAsync(target, 0, 0, n, n, rgba);
    return png(rgba, n);
  }
}

/** GL's rows (bottom up) as a PNG data URL (top down). */
function png(rgba: Uint8Array, n: number): string {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = n;
  const image = new ImageData(n, n);
  const row = n * 4;
  for (let y = 0; y < n; y++) image.data.set(rgba.subarray((n - 1 - y) * row, (n - y) * row), y * row);
  // a canvas in memory, not on the GPU: setting up an accelerated one took 0.4 s in software GL
  canvas.getContext('2d', { willReadFrequently: true })!.putImageData(image, 0, 0);
  return canvas.toDataURL('image/png');
}
