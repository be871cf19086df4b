// The glued torus drawn by WebGL2 under the Morph's torus canvas. Everything it draws comes from wasm: the mesh
// (re-sent only when the roll moves it), the chart's cell colours as a texture (re-sent on every repaint, one
// texel a cell, no smoothing) and the camera's matrices; the canvas above paints the edges, path and markers.
// `TorusGl.on(canvas)` is null where the browser has no WebGL2; the canvas then paints the surface itself.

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

export class TorusGl {
  /** A renderer on `canvas`, or null without WebGL2 (or when its shaders do not build). */
  static on(canvas) {
    const gl = canvas.getContext('webgl2', { antialias: true, preserveDrawingBuffer: true, premultipliedAlpha: true });
    if (!gl) return null;
    try {
      return new TorusGl(canvas, gl);
    } catch {
      return null;
    }
  }

  constructor(canvas, gl) {
    this.canvas = canvas;
    this.gl = gl;
    this.program = TorusGl.link(gl);
    this.loc = {
      p: gl.getAttribLocation(this.program, 'p'),
      n: gl.getAttribLocation(this.program, 'n'),
      st: gl.getAttribLocation(this.program, 'st'),
      clip: gl.getUniformLocation(this.program, 'clip'),
      rot: gl.getUniformLocation(this.program, 'rot'),
    };
    this.vao = gl.createVertexArray();
    this.vertices = gl.createBuffer();
    this.indices = gl.createBuffer();
    this.texture = gl.createTexture();
    this.roll = null;
    this.count = 0;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    for (const [k, v] of [[gl.TEXTURE_MIN_FILTER, gl.NEAREST], [gl.TEXTURE_MAG_FILTER, gl.NEAREST],
      [gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE], [gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE]]) gl.texParameteri(gl.TEXTURE_2D, k, v);
  }

  static link(gl) {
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

  /** Sends the mesh at the handle's current roll (8 floats a vertex: position, normal, texture s and t). */
  uploadMesh(handle) {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.vertices);
    gl.bufferData(gl.ARRAY_BUFFER, handle.torusVertices(), gl.DYNAMIC_DRAW);
    for (const [loc, size, offset] of [[this.loc.p, 3, 0], [this.loc.n, 3, 12], [this.loc.st, 2, 24]]) {
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, size, gl.FLOAT, false, 32, offset);
    }
    if (!this.count) {
      const idx = handle.torusIndices();
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, this.indices);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, idx, gl.STATIC_DRAW);
      this.count = idx.length;
    }
    gl.bindVertexArray(null);
  }

  /** Draws the surface for readout `r` at the size of the canvas it lies under (`over`). */
  draw(handle, r, over) {
    const gl = this.gl;
    if (this.canvas.width !== over.width || this.canvas.height !== over.height) {
      this.canvas.width = over.width;
      this.canvas.height = over.height;
    }
    if (this.roll !== r.torus.roll) {
      this.uploadMesh(handle);
      this.roll = r.torus.roll;
    }
    const texels = handle.torusTexture();
    if (texels.length !== r.n1 * r.n2 * 4) return;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, r.n2, r.n1, 0, gl.RGBA, gl.UNSIGNED_BYTE, texels);
    const m = handle.torusMatrices();
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.useProgram(this.program);
    gl.uniformMatrix4fv(this.loc.clip, false, m.subarray(0, 16));
    gl.uniformMatrix3fv(this.loc.rot, false, m.subarray(16, 25));
    gl.bindVertexArray(this.vao);
    gl.drawElements(gl.TRIANGLES, this.count, gl.UNSIGNED_INT, 0);
    gl.bindVertexArray(null);
  }

  /** Lets the context go (the element is leaving the page). */
  destroy() {
    this.gl.getExtension('WEBGL_lose_context')?.loseContext();
  }
}
