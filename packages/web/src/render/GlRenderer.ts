import type { View } from './view.ts';

const vertexShader = `#version 300 es
in vec2 aPos;
in vec2 aUv;
uniform vec4 uMap; // image px -> clip: scale.xy, offset.xy
out vec2 vUv;
void main() {
  vUv = aUv;
  gl_Position = vec4(aPos * uMap.xy + uMap.zw, 0.0, 1.0);
}`;

const fragmentShader = `#version 300 es
precision mediump float;
in vec2 vUv;
uniform sampler2D uTex;
out vec4 colour;
void main() { colour = texture(uTex, vUv); }`;

/** Something WebGL can take pixels from. */
export type TextureSource = ImageBitmap | HTMLCanvasElement | OffscreenCanvas;

/**
 * Draws the picture with WebGL2: the paper, then the plate (the picture with the character painted over
 * by its background), then the mesh textured with the picture's own pixels at the posed vertices.
 */
export class GlRenderer {
  readonly gl: WebGL2RenderingContext;
  private readonly program: WebGLProgram;
  private readonly uMap: WebGLUniformLocation;
  private readonly quad: { vao: WebGLVertexArrayObject; pos: WebGLBuffer };
  private mesh: { vao: WebGLVertexArrayObject; pos: WebGLBuffer; index: WebGLBuffer; count: number; scratch: Float32Array; wound: Uint32Array; ordered: Uint32Array } | null = null;
  private picture: { source: TextureSource; tex: WebGLTexture } | null = null;
  private plate: { source: TextureSource; tex: WebGLTexture } | null = null;
  readonly maxTextureSize: number;

  constructor(readonly canvas: HTMLCanvasElement) {
    const gl = canvas.getContext('webgl2', { alpha: false, antialias: true, preserveDrawingBuffer: true });
    if (!gl) throw { code: 'NO_WEBGL', message: 'this browser cannot draw with WebGL2' };
    this.gl = gl;
    this.maxTextureSize = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
    this.program = link(gl);
    this.uMap = gl.getUniformLocation(this.program, 'uMap')!;
    const vao = gl.createVertexArray()!;
    gl.bindVertexArray(vao);
    const pos = this.attribute('aPos', new Float32Array(8), gl.DYNAMIC_DRAW);
    this.attribute('aUv', new Float32Array([0, 0, 1, 0, 0, 1, 1, 1]), gl.STATIC_DRAW);
    this.quad = { vao, pos };
    gl.bindVertexArray(null);
  }

  /** Sets the picture texture (the mesh's pixels) and the plate under it (null: plain paper). */
  setTextures(picture: TextureSource | null, plate: TextureSource | null): void {
    this.picture = this.replace(this.picture, picture);
    this.plate = this.replace(this.plate, plate);
  }

  /** Uploads a texture only when its source changed (a 4096² upload is not free). */
  private replace(old: { source: TextureSource; tex: WebGLTexture } | null, source: TextureSource | null) {
    if (old?.source === source) return old;
    if (old) this.gl.deleteTexture(old.tex);
    return source ? { source, tex: this.upload(source) } : null;
  }

  /** Sets the mesh: rest vertices give the texture coordinates; triangles are fixed (wound to face front at rest). */
  setMesh(rest: Float64Array, triangles: Uint32Array, width: number, height: number): void {
    const gl = this.gl;
    if (this.mesh) gl.deleteVertexArray(this.mesh.vao);
    const uv = new Float32Array(rest.length);
    for (let i = 0; i < rest.length; i += 2) {
      // Vertices sit on pixel centres: pixel c spans [c, c + 1) in texture space.
      uv[i] = (rest[i] + 0.5) / width;
      uv[i + 1] = (rest[i + 1] + 0.5) / height;
    }
    const vao = gl.createVertexArray()!;
    gl.bindVertexArray(vao);
    const scratch = new Float32Array(rest.length);
    const pos = this.attribute('aPos', scratch, gl.DYNAMIC_DRAW);
    this.attribute('aUv', uv, gl.STATIC_DRAW);
    const index = gl.createBuffer()!;
    const wound = frontFacing(rest, triangles);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, index);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, wound, gl.DYNAMIC_DRAW);
    gl.bindVertexArray(null);
    this.mesh = { vao, pos, index, count: triangles.length, scratch, wound, ordered: new Uint32Array(wound.length) };
  }

  /**
   * Sets the order the mesh's triangles are painted in (later on top), e.g. `paintOrder`: ids into the triangles
   * `setMesh` was given. Ignored when its length is not the mesh's triangle count.
   */
  setOrder(order: Uint32Array): void {
    const m = this.mesh;
    if (!m || 3 * order.length !== m.count) return;
    for (let i = 0; i < order.length; i++) {
      const t = 3 * order[i];
      m.ordered[3 * i] = m.wound[t];
      m.ordered[3 * i + 1] = m.wound[t + 1];
      m.ordered[3 * i + 2] = m.wound[t + 2];
    }
    const gl = this.gl;
    gl.bindVertexArray(m.vao);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, m.index);
    gl.bufferSubData(gl.ELEMENT_ARRAY_BUFFER, 0, m.ordered);
    gl.bindVertexArray(null);
  }

  clearMesh(): void {
    this.mesh = null;
  }

  /** Draws one frame: paper colour, plate over the picture's frame, posed mesh. */
  draw(view: View, dpr: number, frame: { width: number; height: number } | null, vertices: Float64Array | null, paper: [number, number, number]): void {
    const gl = this.gl;
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.clearColor(paper[0] / 255, paper[1] / 255, paper[2] / 255, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    if (!frame) return;
    gl.useProgram(this.program);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    // image px -> CSS px -> clip space (y up).
    const w = this.canvas.width / dpr;
    const h = this.canvas.height / dpr;
    gl.uniform4f(this.uMap, (2 * view.scale) / w, (-2 * view.scale) / h, (2 * view.ox) / w - 1, 1 - (2 * view.oy) / h);
    gl.activeTexture(gl.TEXTURE0);
    if (this.plate) {
      gl.bindTexture(gl.TEXTURE_2D, this.plate.tex);
      gl.bindVertexArray(this.quad.vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, this.quad.pos);
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, new Float32Array([0, 0, frame.width, 0, 0, frame.height, frame.width, frame.height]));
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    }
    if (this.mesh && this.picture && vertices) {
      const m = this.mesh;
      for (let i = 0; i < vertices.length; i++) m.scratch[i] = vertices[i];
      gl.bindTexture(gl.TEXTURE_2D, this.picture.tex);
      gl.bindVertexArray(m.vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, m.pos);
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, m.scratch);
      // Every triangle faces front at rest (`setMesh`), so the GPU drops exactly those the pose turns over: a fold's
      // flap, whose place the fold's other layer covers (a jagged wedge of stretched ink at a rigid hinge before).
      gl.enable(gl.CULL_FACE);
      gl.cullFace(gl.BACK);
      gl.drawElements(gl.TRIANGLES, m.count, gl.UNSIGNED_INT, 0);
      gl.disable(gl.CULL_FACE);
    }
    gl.bindVertexArray(null);
  }

  private attribute(name: string, data: Float32Array, usage: number): WebGLBuffer {
    const gl = this.gl;
    const buffer = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, usage);
    const loc = gl.getAttribLocation(this.program, name);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 2, gl.FLOAT, false, 0, 0);
    return buffer;
  }

  private upload(source: TextureSource): WebGLTexture {
    const gl = this.gl;
    const tex = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, true);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, source);
    gl.generateMipmap(gl.TEXTURE_2D);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    return tex;
  }
}

/**
 * The triangles, each with a negative signed area in image pixels (y down): counter-clockwise on screen, WebGL's
 * front face once y is flipped to clip space, whichever way the mesh winds them (a copy, two corners swapped where needed).
 */
function frontFacing(rest: Float64Array, triangles: Uint32Array): Uint32Array {
  const out = Uint32Array.from(triangles);
  for (let t = 0; t + 2 < out.length; t += 3) {
    const [a, b, c] = [out[t], out[t + 1], out[t + 2]];
    const area = (rest[2 * b] - rest[2 * a]) * (rest[2 * c + 1] - rest[2 * a + 1]) - (rest[2 * c] - rest[2 * a]) * (rest[2 * b + 1] - rest[2 * a + 1]);
    if (area > 0) [out[t + 1], out[t + 2]] = [c, b];
  }
  return out;
}

function link(gl: WebGL2RenderingContext): WebGLProgram {
  const program = gl.createProgram()!;
  for (const [type, source] of [[gl.VERTEX_SHADER, vertexShader], [gl.FRAGMENT_SHADER, fragmentShader]] as const) {
    const shader = gl.createShader(type)!;
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(shader) ?? 'shader failed');
    gl.attachShader(program, shader);
  }
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program) ?? 'link failed');
  return program;
}
