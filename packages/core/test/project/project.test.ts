import { describe, expect, it } from 'vitest';
import { createProject } from '../../src/project/createProject.ts';
import { serializeProject } from '../../src/project/serializeProject.ts';
import { parseProject } from '../../src/project/parseProject.ts';
import { migrateProject } from '../../src/project/migrateProject.ts';
import { projectPicture } from '../../src/project/projectPicture.ts';
import { projectVersion } from '../../src/project/projectSchema.ts';
import { bytesToBase64 } from '../../src/project/bytesToBase64.ts';
import { base64ToBytes } from '../../src/project/base64ToBytes.ts';
import { encodePng } from '../../src/export/encodePng.ts';
import type { Animation } from '../../src/animate/Animation.ts';
import { HoneError } from '../../src/errors.ts';

const picture = { width: 3, height: 2, data: Uint8Array.from({ length: 24 }, (_, i) => (i * 37) % 256) };
const png = encodePng(picture);
const animation: Animation = {
  name: 'wave', duration: 2, fps: 24, loop: true, boneCount: 3,
  rotations: [{ bone: 1, keys: [{ time: 0, angle: 0, easing: 'ease-in-out' }, { time: 1, angle: 0.5, easing: 'step' }] }],
  figure: [], figurePivot: [1, 2], ikTargets: [], pins: [],
};

function refused(text: string): string {
  try {
    parseProject(text);
  } catch (error) {
    expect(error).toBeInstanceOf(HoneError);
    expect((error as HoneError).code).toBe('NOT_A_PROJECT');
    return (error as HoneError).message;
  }
  throw new Error('not refused');
}

describe('project files', () => {
  it('round-trips picture, settings, poses and animation exactly', () => {
    const project = createProject({ png, detail: 0.3, bendJoints: false, animation, poses: [{ name: 'up', angles: [0, 1, 2], root: [1, 0, 0, 1, 5, 6] }] });
    const back = parseProject(serializeProject(project));
    expect(back).toEqual(project);
    expect(back.version).toBe(projectVersion);
    const decoded = projectPicture(back);
    expect(decoded.width).toBe(3);
    expect(Array.from(decoded.data)).toEqual(Array.from(picture.data));
  });

  it('base64 round-trips any bytes', () => {
    const bytes = Uint8Array.from({ length: 70_000 }, (_, i) => (i * 7919) % 256);
    expect(Array.from(base64ToBytes(bytesToBase64(bytes)))).toEqual(Array.from(bytes));
    expect(Array.from(base64ToBytes(`data:image/png;base64,${bytesToBase64(bytes.subarray(0, 5))}`))).toEqual(Array.from(bytes.subarray(0, 5)));
  });

  it('migrates a version 0 draft (image data URL, settings, timeline) to the current version', () => {
    const v0 = { hone: 'project', version: 0, image: `data:image/png;base64,${bytesToBase64(png)}`, settings: { detail: 0.7, bends: false }, timeline: animation };
    const migrated = migrateProject(v0);
    expect(migrated.version).toBe(projectVersion);
    const project = parseProject(JSON.stringify(v0));
    expect(project.rig).toEqual({ detail: 0.7, bendJoints: false, root: null });
    expect(project.picture).toMatchObject({ width: 3, height: 2 });
    expect(project.animation).toEqual(animation);
    expect(projectPicture(project).data.length).toBe(24);
    expect(v0.version).toBe(0); // the input is not modified
  });

  it('refuses foreign, damaged and newer files with NOT_A_PROJECT', () => {
    const good = serializeProject(createProject({ png, animation }));
    expect(refused('{"format": "hone-rig", "version": 1}')).toMatch(/not a Hone project/);
    expect(refused('[1, 2]')).toMatch(/not a Hone project/);
    expect(refused(good.slice(0, good.length / 2))).toMatch(/damaged: not valid JSON/);
    expect(refused(good.replace(`"version": ${projectVersion}`, '"version": 7'))).toMatch(/newer Hone/);
    expect(refused(good.replace('"duration": 2', '"duration": "2"'))).toMatch(/damaged: animation\.duration/);
    expect(refused(good.replace('"easing": "step"', '"easing": "bounce"'))).toMatch(/damaged: animation\.rotations\.0\.keys\.1\.easing/);
    expect(refused(good.replace('"width": 3', '"width": 4'))).toMatch(/the picture is 3×2, the file says 4×2/);
    const project = JSON.parse(good);
    project.picture.data = bytesToBase64(new TextEncoder().encode('GIF89a not a png at all'));
    expect(refused(JSON.stringify(project))).toMatch(/not a PNG/);
    project.animation.rotations[0].keys.reverse();
    project.picture.data = bytesToBase64(png);
    expect(refused(JSON.stringify(project))).toMatch(/sorted by time/);
  });

  it('version 2 holds joint limits, ARAP pins (and pin anchors), cuts and skeleton edits, and round-trips them', () => {
    const keyed: Animation = { ...animation, pins: [{ id: 0, anchor: [1.5, 2.25], keys: [{ time: 0, x: 1, y: 2, easing: 'linear' }] }], ikTargets: [{ id: 2, keys: [{ time: 0.5, x: 3, y: 4, easing: 'ease-out' }] }] };
    const project = createProject({
      png, animation: keyed,
      limits: Float64Array.of(-0.5, 0.5, NaN, 1, -Infinity, NaN),
      pins: Float64Array.of(1, 2, 3.5, 4),
      cuts: [[[0, 0], [1, 1], [2, 0.5]], [[2, 2], [0, 2]]],
      skeletonEdits: [{ type: 'moveJoint', at: [1, 2], to: [3, 4] }, { type: 'setRoot', at: [0, 0] }],
    });
    expect(project.version).toBe(2);
    expect(project.limits).toEqual([[-0.5, 0.5], [null, 1], [null, null]]);
    expect(project.pins).toEqual([[1, 2], [3.5, 4]]);
    const text = serializeProject(project);
    const back = parseProject(text);
    expect(back).toEqual(project);
    expect(serializeProject(parseProject(serializeProject(back)))).toBe(serializeProject(back));
    expect(back.animation!.pins[0].anchor).toEqual([1.5, 2.25]);
    // Empty extras are left out of the file; the file still opens.
    const plain = createProject({ png, limits: undefined, pins: [], cuts: [], skeletonEdits: [] });
    expect(Object.keys(plain)).not.toContain('pins');
    expect(Object.keys(plain)).not.toContain('cuts');
    expect(Object.keys(plain)).not.toContain('skeletonEdits');
    expect(parseProject(serializeProject(plain))).toEqual(plain);
  });

  it('migrates a version 1 file (skeletonEdits always [], no limits, pins or cuts) to version 2 unchanged otherwise', () => {
    const v1 = {
      format: 'hone-project', version: 1, app: 'hone 0.1.0',
      picture: { mediaType: 'image/png', width: 3, height: 2, data: bytesToBase64(png) },
      rig: { detail: 0.4, bendJoints: true, root: 3 },
      skeletonEdits: [],
      poses: [{ name: 'current', angles: [0, 1, 2], root: [1, 0, 0, 1, 0, 0] }],
      animation,
    };
    const project = parseProject(JSON.stringify(v1));
    expect(project).toEqual({ ...v1, version: 2 });
    expect(v1.version).toBe(1);
    expect(parseProject(serializeProject(project))).toEqual(project);
  });

  it('refuses damaged version 2 extras with the path of the problem', () => {
    const good = JSON.parse(serializeProject(createProject({ png, animation, limits: [0, 1], pins: [1, 2], cuts: [[[0, 0], [1, 1]]] })));
    const damaged = (patch: (p: Record<string, any>) => void) => {
      const copy = structuredClone(good);
      patch(copy);
      return refused(JSON.stringify(copy));
    };
    expect(damaged((p) => (p.limits = [[0, 'x']]))).toMatch(/damaged: limits\.0\.1/);
    expect(damaged((p) => (p.pins = [[1]]))).toMatch(/damaged: pins\.0/);
    expect(damaged((p) => (p.cuts = [[[0, 0]]]))).toMatch(/damaged: cuts\.0/);
    expect(damaged((p) => (p.skeletonEdits = [{ type: 'spin', at: [0, 0] }]))).toMatch(/damaged: skeletonEdits\.0/);
    expect(damaged((p) => (p.animation.pins = [{ id: 0, keys: [], anchor: [0, NaN] }]))).toMatch(/damaged: animation\.pins\.0\.anchor/);
  });
});
