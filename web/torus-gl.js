// The glued torus drawn by WebGL2 under the Morph's torus canvas. Everything it draws comes from wasm: the mesh
// (re-sent only when the roll moves it), the chart's cell colours as a texture (re-sent only when they changed; one
// texel a cell, no smoothing) and the camera's matrices; the canvas above paints the edges, path and markers.
//
// One WebGL2 context serves every Morph on the page (browsers keep only a few contexts alive, and a page may hold
// ten Morphs or mount and unmount them a hundred times): each draws into the shared OffscreenCanvas and hands the
// frame to its own layer as an ImageBitmap (a transfer, not a pixel read-back). `TorusGl.on(layer)` is null where
// the browser has no WebGL2 in an OffscreenCanvas (or the context was lost); the Morph's canvas then paints the
// surface itself.

const VERTEX = `#version 300 es
in vec3 p;
in vec3 n;
in vec2 st;
uniform mat4 clip;
uniform mat3 rot;
out vec2 vst;
out float shade;
void main() {
  gl_Position = clip * vec4(p, 1.0);
  vst = st;
  shade = 0.55 + 0.45 * abs((rot * n).y);
}`;

const FRAGMENT = `#version 300 es
precision mediump float;
in vec2 vst;
in float shade;
uniform sampler2D tex;
out vec4 colour;
void main() {
  vec4 c = texture(tex, vst);
  colour = vec4(c.rgb * shade, 1.0);
}`;

/** The page's one context: { canvas, gl, program, loc }, false once it is known to be unavailable or lost. */
let shared = null;

function link(gl) {
  const shader = (type, text) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, text);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? 'shader');
    return s;
  };
  const p = gl.createProgram();
  gl.attachShader(p, shader(gl.VERTEX_SHADER, VERTEX));
  gl.attachShader(p, shader(gl.FRAGMENT_SHADER, FRAGMENT));
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(p) ?? 'program');
  return p;
}

function context() {
  if (shared !== null) return shared || null;
  if (typeof OffscreenCanvas === 'undefined') return (shared = false) || null;
  const canvas = new OffscreenCanvas(1, 1);
  let gl = null;
  try {
    gl = canvas.getContext('webgl2', { antialias: false, premultipliedAlpha: true });
  } catch {
    gl = null;
  }
  if (!gl) return (shared = false) || null;
  try {
    const program = link(gl);
    const loc = Object.fromEntries(['p', 'n', 'st'].map((a) => [a, gl.getAttribLocation(program, a)]));
    loc.clip = gl.getUniformLocation(program, 'clip');
    loc.rot = gl.getUniformLocation(program, 'rot');
    canvas.addEventListener('webglcontextlost', () => { shared = false; });
    shared = { canvas, gl, program, loc };
  } catch {
    shared = false;
  }
  return shared || null;
}

export class TorusGl {
  /** A renderer for one Morph, drawing into `layer` (a 2-D canvas under its torus canvas), or null without WebGL2. */
  static on(layer) {
    const ctx = context();
    const out = ctx && layer.getContext('bitmaprenderer');
    return out ? new TorusGl(ctx, layer, out) : null;
  }

  constructor(ctx, layer, out) {
    this.ctx = ctx;
    this.layer = layer;
    this.out = out;
    const gl = ctx.gl;
    this.vao = gl.createVertexArray();
    this.vertices = gl.createBuffer();
    this.indices = gl.createBuffer();
    this.texture = gl.createTexture();
    this.roll = null;
    this.count = 0;
    this.texSize = null;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    for (const [k, v] of [[gl.TEXTURE_MIN_FILTER, gl.NEAREST], [gl.TEXTURE_MAG_FILTER, gl.NEAREST],
      [gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE], [gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE]]) gl.texParameteri(gl.TEXTURE_2D, k, v);
  }

  /** Sends the mesh at the handle's current roll (8 floats a vertex: position, normal, texture s and t). */
  uploadMesh(handle) {
    const { gl, loc } = this.ctx;
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.vertices);
    gl.bufferData(gl.ARRAY_BUFFER, handle.torusVertices(), gl.DYNAMIC_DRAW);
    for (const [at, size, offset] of [[loc.p, 3, 0], [loc.n, 3, 12], [loc.st, 2, 24]]) {
      gl.enableVertexAttribArray(at);
      gl.vertexAttribPointer(at, size, gl.FLOAT, false, 32, offset);
    }
    if (!this.count) {
      const idx = handle.torusIndices();
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.indices);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, idx, gl.STATIC_DRAW);
      this.count = idx.length;
    }
    gl.bindVertexArray(null);
  }

  /** Sends the raster's texels when they changed since the last draw (the handle sends none otherwise). */
  uploadTexture(handle, r) {
    const gl = this.ctx.gl;
    const size = `${r.n2}x${r.n1}`;
    const texels = handle.torusTexture(this.texSize !== size);
    if (texels.length !== r.n1 * r.n2 * 4) return;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, r.n2, r.n1, 0, gl.RGBA, gl.UNSIGNED_BYTE, texels);
    this.texSize = size;
  }

  /** Draws the surface for readout `r` at the size of the canvas it lies under (`over`); false once the page's
   * context is lost (the Morph then paints the surface itself). */
  draw(handle, r, over) {
    if (shared !== this.ctx) return false;
    const { gl, canvas, program, loc } = this.ctx;
    const [w, hgt] = [over.width, over.height];
    if (canvas.width !== w || canvas.height !== hgt) [canvas.width, canvas.height] = [w, hgt];
    if (this.roll !== r.torus.roll) {
      this.uploadMesh(handle);
      this.roll = r.torus.roll;
    }
    this.uploadTexture(handle, r);
    const m = handle.torusMatrices();
    gl.viewport(0, 0, w, hgt);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    // The closed torus never shows a face turned away (counterclockwise on screen is the side facing the viewer);
    // the open square and cylinder show both sides.
    if (r.torus.stage === 'torus') gl.enable(gl.CULL_FACE);
    else gl.disable(gl.CULL_FACE);
    gl.useProgram(program);
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.uniformMatrix4fv(loc.clip, false, m.subarray(0, 16));
    gl.uniformMatrix3fv(loc.rot, false, m.subarray(16, 25));
    gl.bindVertexArray(this.vao);
    gl.drawElements(gl.TRIANGLES, this.count, gl.UNSIGNED_INT, 0);
    gl.bindVertexArray(null);
    this.out.transferFromImageBitmap(canvas.transferToImageBitmap());
    return true;
  }

  /** Frees this Morph's buffers and texture (the page's context stays for the others). */
  destroy() {
    if (shared !== this.ctx) return;
    const gl = this.ctx.gl;
    gl.deleteVertexArray(this.vao);
    gl.deleteBuffer(this.vertices);
    gl.deleteBuffer(this.indices);
    gl.deleteTexture(this.texture);
  }
}
