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
    expect(refused(good.replace('"version": 1', '"version": 7'))).toMatch(/newer Hone/);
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
});
