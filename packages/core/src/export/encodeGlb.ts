import { Document, WebIO, type Node } from '@gltf-transform/core';
import type { Animation } from '../animate/Animation.ts';
import type { Puppet } from '../animate/buildPuppet.ts';
import { frameTimes } from '../animate/frameTimes.ts';
import { sampleAnimation } from '../animate/sampleAnimation.ts';
import { solveKeyedIK } from '../animate/solveKeyedIK.ts';
import { HoneError } from '../errors.ts';

/** Options of {@link encodeGlb}. */
export interface GlbOptions {
  /** Picture width and height in pixels (texture coordinates are pixel / size). */
  readonly width: number;
  readonly height: number;
  /** glTF units per image pixel. Default 0.01: 100 px = 1 unit (a metre in most engines). */
  readonly unitsPerPixel?: number;
}

/**
 * Encodes a puppet and its animation as glTF 2.0 binary (.glb) with @gltf-transform/core.
 *
 * - Mesh: the puppet's mesh (refined deformation mesh or contour CDT) as a flat textured mesh in the XY
 *   plane, facing +Z, double-sided, alpha-blended. glTF is y-up: image (x, y) maps to
 *   ((x − cx)·u, (bottom − y)·u, 0), u = `unitsPerPixel`, cx = the mesh's horizontal centre, bottom = its
 *   lowest point, so the origin lies on the ground under the character.
 * - Texture: `texturePng` (e.g. the cut-out picture), UV = ((x + ½) / width, (y + ½) / height).
 * - Skin: one joint node per bone, placed at the bone's head (pivot), nested as the bone hierarchy, under
 *   a `root` joint at the root joint; inverse bind matrices are the inverse rest translations. JOINTS_0 /
 *   WEIGHTS_0 are the puppet's 4 skinning slots (transform id `boneCount` = the root joint).
 * - Animation: each animated bone's local rotation about Z as quaternions (positive Hone angles are
 *   clockwise on screen, so they turn by −angle about +Z), and the root's translation and rotation, baked at
 *   the animation's frame times (plus its end for a loop), linear. Keyed IK targets are baked in (chains
 *   re-solved per frame); keyed ARAP pins are not (a skin cannot hold a free-form shape: they are left out).
 * @param puppet From `buildPuppet`.
 * @param animation Over the puppet's bones, or null for a still rig.
 * @param texturePng PNG bytes of the texture.
 * @param options Picture size, units.
 * @returns The .glb bytes.
 * @throws HoneError `BAD_ARGUMENT` when the animation is for another bone count or the size is not positive.
 * @example const glb = await encodeGlb(puppet, animation, encodePng(texture), { width: 508, height: 602 })
 */
export async function encodeGlb(puppet: Puppet, animation: Animation | null, texturePng: Uint8Array, options: GlbOptions): Promise<Uint8Array> {
  const boneCount = puppet.hierarchy.boneHead.length;
  if (animation && animation.boneCount !== boneCount) throw new HoneError('BAD_ARGUMENT', `animation has ${animation.boneCount} bones, the puppet ${boneCount}`);
  if (!(options.width > 0 && options.height > 0)) throw new HoneError('BAD_ARGUMENT', 'picture size must be positive');
  const frame = glFrame(puppet.mesh.vertices, options.unitsPerPixel ?? 0.01);
  const doc = new Document();
  const buffer = doc.createBuffer();
  const joints = buildJoints(doc, puppet, frame);
  const ibm = new Float32Array(16 * joints.nodes.length);
  joints.positions.forEach((p, j) => ibm.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p[0], -p[1], 0, 1], 16 * j));
  const skin = doc.createSkin('skeleton').setInverseBindMatrices(doc.createAccessor().setType('MAT4').setArray(ibm).setBuffer(buffer)).setSkeleton(joints.root);
  for (const node of joints.nodes) skin.addJoint(node);
  const mesh = buildMesh(doc, buffer, puppet, texturePng, options, frame);
  const meshNode = doc.createNode('character').setMesh(mesh).setSkin(skin);
  const scene = doc.createScene('scene').addChild(meshNode).addChild(joints.root);
  doc.getRoot().setDefaultScene(scene);
  if (animation) addAnimation(doc, buffer, puppet, animation, joints, frame);
  return new WebIO().writeBinary(doc);
}

/** Image pixels → glTF units. */
interface GlFrame {
  readonly u: number;
  readonly cx: number;
  readonly bottom: number;
}

function glFrame(vertices: Float64Array, u: number): GlFrame {
  if (!(u > 0)) throw new HoneError('BAD_ARGUMENT', `units per pixel ${u} is not positive`);
  let minX = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i < vertices.length; i += 2) {
    minX = Math.min(minX, vertices[i]);
    maxX = Math.max(maxX, vertices[i]);
    maxY = Math.max(maxY, vertices[i + 1]);
  }
  return { u, cx: (minX + maxX) / 2, bottom: maxY };
}

function toGl(frame: GlFrame, x: number, y: number): [number, number] {
  return [(x - frame.cx) * frame.u, (frame.bottom - y) * frame.u];
}

interface Joints {
  /** Joint nodes in skin order: bone 0 .. boneCount − 1, then the root. */
  readonly nodes: Node[];
  /** Rest world position (glTF XY) per skin joint. */
  readonly positions: [number, number][];
  readonly root: Node;
}

function buildJoints(doc: Document, puppet: Puppet, frame: GlFrame): Joints {
  const { hierarchy, skeleton } = puppet;
  const at = (j: number) => toGl(frame, skeleton.joints[2 * j], skeleton.joints[2 * j + 1]);
  const rootPosition = at(hierarchy.root);
  const root = doc.createNode('root').setTranslation([rootPosition[0], rootPosition[1], 0]);
  const boneCount = hierarchy.boneHead.length;
  const nodes: Node[] = new Array(boneCount);
  const positions: [number, number][] = new Array(boneCount + 1);
  for (let i = 0; i < hierarchy.order.length; i++) {
    const k = hierarchy.order[i];
    const parent = hierarchy.boneParent[k];
    const p = at(hierarchy.boneHead[k]);
    const origin = parent < 0 ? rootPosition : positions[parent];
    positions[k] = p;
    nodes[k] = doc.createNode(`bone-${k}`).setTranslation([p[0] - origin[0], p[1] - origin[1], 0]);
    (parent < 0 ? root : nodes[parent]).addChild(nodes[k]);
  }
  positions[boneCount] = rootPosition;
  return { nodes: [...nodes, root], positions, root };
}

function buildMesh(doc: Document, buffer: ReturnType<Document['createBuffer']>, puppet: Puppet, png: Uint8Array, options: GlbOptions, frame: GlFrame) {
  const { vertices, triangles } = puppet.mesh;
  const n = vertices.length >> 1;
  const position = new Float32Array(3 * n);
  const uv = new Float32Array(2 * n);
  const normal = new Float32Array(3 * n);
  for (let v = 0; v < n; v++) {
    const [x, y] = toGl(frame, vertices[2 * v], vertices[2 * v + 1]);
    position.set([x, y, 0], 3 * v);
    uv.set([(vertices[2 * v] + 0.5) / options.width, (vertices[2 * v + 1] + 0.5) / options.height], 2 * v);
    normal[3 * v + 2] = 1;
  }
  const indices = new Uint32Array(triangles.length);
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
    const cross = (position[3 * b] - position[3 * a]) * (position[3 * c + 1] - position[3 * a + 1]) - (position[3 * b + 1] - position[3 * a + 1]) * (position[3 * c] - position[3 * a]);
    // glTF front faces are counter-clockwise seen from +Z.
    indices.set(cross >= 0 ? [a, b, c] : [a, c, b], t);
  }
  const { joints, weights } = skinAttributes(puppet);
  const accessor = (type: 'SCALAR' | 'VEC2' | 'VEC3' | 'VEC4', array: Float32Array | Uint16Array | Uint32Array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const texture = doc.createTexture('picture').setImage(png).setMimeType('image/png');
  const material = doc.createMaterial('character').setBaseColorTexture(texture).setAlphaMode('BLEND').setDoubleSided(true).setMetallicFactor(0).setRoughnessFactor(1);
  const primitive = doc
    .createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', position))
    .setAttribute('NORMAL', accessor('VEC3', normal))
    .setAttribute('TEXCOORD_0', accessor('VEC2', uv))
    .setAttribute('JOINTS_0', accessor('VEC4', joints))
    .setAttribute('WEIGHTS_0', accessor('VEC4', weights))
    .setIndices(accessor('SCALAR', n < 65536 ? Uint16Array.from(indices) : indices))
    .setMaterial(material);
  return doc.createMesh('character').addPrimitive(primitive);
}

/** The puppet's 4 slots, weights renormalised in float32 (validators check the sum to 1 in float32). */
function skinAttributes(puppet: Puppet): { joints: Uint16Array; weights: Float32Array } {
  const joints = Uint16Array.from(puppet.weights.bones);
  const weights = Float32Array.from(puppet.weights.weights);
  for (let s = 0; s < weights.length; s += 4) {
    for (let i = 0; i < 4; i++) if (!(weights[s + i] > 0)) { weights[s + i] = 0; joints[s + i] = 0; }
    const sum = weights[s] + weights[s + 1] + weights[s + 2] + weights[s + 3];
    if (!(sum > 0)) { weights.set([1, 0, 0, 0], s); continue; }
    for (let i = 0; i < 4; i++) weights[s + i] = Math.fround(weights[s + i] / sum);
    weights[s] = Math.fround(1 - (weights[s + 1] + weights[s + 2] + weights[s + 3]));
  }
  return { joints, weights };
}

function addAnimation(doc: Document, buffer: ReturnType<Document['createBuffer']>, puppet: Puppet, animation: Animation, joints: Joints, frame: GlFrame): void {
  const times = frameTimes(animation);
  if (animation.loop) times.push(animation.duration);
  // Keyed IK targets are baked: each frame's chains re-solved (within the puppet's limits) into its joint rotations.
  const poses = times.map((t) => {
    const pose = sampleAnimation(animation, t);
    return pose.ikTargets.length > 0 ? { ...pose, angles: solveKeyedIK(puppet.hierarchy, puppet.skeleton.joints, pose, puppet.limits) } : pose;
  });
  const input = doc.createAccessor().setType('SCALAR').setArray(Float32Array.from(times)).setBuffer(buffer);
  const clip = doc.createAnimation(animation.name);
  const channel = (node: Node, path: 'rotation' | 'translation', values: Float32Array, type: 'VEC3' | 'VEC4') => {
    const sampler = doc.createAnimationSampler().setInput(input).setOutput(doc.createAccessor().setType(type).setArray(values).setBuffer(buffer)).setInterpolation('LINEAR');
    clip.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler));
  };
  const animated = new Set(animation.rotations.map((track) => track.bone));
  for (const pose of poses) pose.angles.forEach((angle, bone) => angle !== 0 && animated.add(bone));
  for (const bone of [...animated].sort((a, b) => a - b)) {
    if (!joints.nodes[bone]) continue;
    const q = new Float32Array(4 * times.length);
    poses.forEach((pose, i) => q.set(zQuaternion(-pose.angles[bone]), 4 * i));
    channel(joints.nodes[bone], 'rotation', q, 'VEC4');
  }
  if (animation.figure.length > 0) {
    const rootPosition = joints.positions[joints.positions.length - 1];
    const translation = new Float32Array(3 * times.length);
    const rotation = new Float32Array(4 * times.length);
    poses.forEach((pose, i) => {
      const m = pose.root;
      const phi = -Math.atan2(m[1], m[0]);
      // Root joint world = T(t)·R(φ); skinning through it must equal the image-space figure affine.
      const [ex, ey] = [m[0] * frame.cx + m[2] * frame.bottom + m[4] - frame.cx, m[1] * frame.cx + m[3] * frame.bottom + m[5] - frame.bottom];
      const cos = Math.cos(phi), sin = Math.sin(phi);
      translation.set([ex * frame.u + cos * rootPosition[0] - sin * rootPosition[1], -ey * frame.u + sin * rootPosition[0] + cos * rootPosition[1], 0], 3 * i);
      rotation.set(zQuaternion(phi), 4 * i);
    });
    channel(joints.root, 'translation', translation, 'VEC3');
    channel(joints.root, 'rotation', rotation, 'VEC4');
  }
}

/** Unit quaternion [x, y, z, w] of a turn by `angle` radians about +Z (counter-clockwise seen from +Z). */
function zQuaternion(angle: number): [number, number, number, number] {
  return [0, 0, Math.sin(angle / 2), Math.cos(angle / 2)];
}
