import type { Easing } from '../../../core/src/animate/Animation.ts';
import type { MotionName } from '../../../core/src/animate/createMotion.ts';
import type { Editor } from '../editor/Editor.ts';
import { allKeyTimes, easingAt, hasKey } from '../model/keys.ts';
import { $ } from './chrome.ts';

/** Layout of the track canvas, CSS pixels. */
const labelWidth = 96;
const rulerHeight = 18;
const rowHeight = 16;
const rightPad = 14;

/**
 * The timeline strip under the canvas: transport (play, loop, time), timing fields, key buttons, easing,
 * motion presets, and a canvas with a ruler, an "all keys" row and one row per animated bone.
 */
export class Timeline {
  private readonly canvas = $<HTMLCanvasElement>('tl-canvas');
  private readonly g = this.canvas.getContext('2d')!;
  private last = '';
  onion = true;
  /** The page starts and stops the playback clock. */
  onPlay: (playing: boolean) => void = () => {};

  constructor(private readonly editor: Editor) {
    const ed = editor;
    $('tl-play').addEventListener('click', () => this.onPlay(!ed.playing));
    $('tl-loop').addEventListener('change', () => ed.setTiming({ loop: $<HTMLInputElement>('tl-loop').checked }));
    $('tl-fps').addEventListener('change', () => ed.setTiming({ fps: Math.round(Number($<HTMLInputElement>('tl-fps').value)) }));
    $('tl-duration').addEventListener('change', () => ed.setTiming({ duration: Number($<HTMLInputElement>('tl-duration').value) }));
    $('tl-key').addEventListener('click', () => ed.setKey());
    $('tl-delete').addEventListener('click', () => ed.deleteKey());
    $('tl-easing').addEventListener('change', () => ed.setKeyEasing($<HTMLSelectElement>('tl-easing').value as Easing));
    $('tl-onion').addEventListener('change', () => {
      this.onion = $<HTMLInputElement>('tl-onion').checked;
      this.last = '';
      ed.selectKey(ed.selectedKey); // redraw
    });
    const motion = $<HTMLSelectElement>('tl-motion');
    motion.addEventListener('change', () => {
      if (motion.value) ed.applyMotion(motion.value as MotionName);
      motion.value = '';
    });
    this.bindCanvas();
  }

  /** Bone rows shown: the bones with a rotation track, ascending. */
  private rows(): number[] {
    return (this.editor.current.animation?.rotations ?? []).filter((t) => t.keys.length > 0).map((t) => t.bone);
  }

  /** Rows of keyed IK targets and ARAP pins, below the bones: their keys select like the "All keys" row's. */
  private targetRows(): { label: string; times: number[] }[] {
    const a = this.editor.current.animation;
    if (!a) return [];
    return [
      ...a.ikTargets.filter((t) => t.keys.length > 0).map((t) => ({ label: `IK joint ${t.id}`, times: t.keys.map((k) => k.time) })),
      ...a.pins.filter((t) => t.keys.length > 0).map((t) => ({ label: `pin ${t.id + 1}`, times: t.keys.map((k) => k.time) })),
    ];
  }

  private xOf(time: number, width: number, duration: number): number {
    return labelWidth + (time / duration) * (width - labelWidth - rightPad);
  }

  private timeOf(x: number, width: number, duration: number): number {
    return ((x - labelWidth) / (width - labelWidth - rightPad)) * duration;
  }

  private bindCanvas(): void {
    const c = this.canvas;
    let scrubbing = false;
    const at = (e: PointerEvent) => {
      const r = c.getBoundingClientRect();
      return { x: e.clientX - r.left, y: e.clientY - r.top, width: r.width };
    };
    c.addEventListener('pointerdown', (e) => {
      const a = this.editor.current.animation;
      if (!a || e.button !== 0) return;
      const p = at(e);
      const key = this.keyAt(p.x, p.y, p.width);
      if (key) {
        this.editor.setTime(key.time);
        this.editor.selectKey(key);
        return;
      }
      this.editor.selectKey(null);
      scrubbing = true;
      c.setPointerCapture(e.pointerId);
      this.onPlay(false);
      this.editor.setTime(this.timeOf(p.x, p.width, a.duration));
    });
    c.addEventListener('pointermove', (e) => {
      const a = this.editor.current.animation;
      if (scrubbing && a) this.editor.setTime(this.timeOf(at(e).x, at(e).width, a.duration));
    });
    const stop = () => void (scrubbing = false);
    c.addEventListener('pointerup', stop);
    c.addEventListener('pointercancel', stop);
  }

  /** The key under CSS point (x, y) of the canvas, or null. */
  keyAt(x: number, y: number, width: number): { time: number; bone: number | null } | null {
    const a = this.editor.current.animation;
    if (!a || y < rulerHeight) return null;
    const row = Math.floor((y - rulerHeight) / rowHeight);
    const rows = this.rows();
    const target = row > rows.length ? this.targetRows()[row - rows.length - 1] : undefined;
    const bone = row === 0 || target ? null : rows[row - 1];
    if (bone === undefined) return null;
    const times = target ? target.times : bone === null ? allKeyTimes(a) : a.rotations.find((t) => t.bone === bone)!.keys.map((k) => k.time);
    let best: number | null = null;
    for (const t of times) {
      if (Math.abs(this.xOf(t, width, a.duration) - x) <= 6 && (best === null || Math.abs(this.xOf(t, width, a.duration) - x) < Math.abs(this.xOf(best, width, a.duration) - x))) best = t;
    }
    return best === null ? null : { time: best, bone };
  }

  /** Brings the controls and the track canvas in line with the editor (cheap when nothing changed). */
  update(): void {
    const ed = this.editor;
    const a = ed.current.animation;
    const hasRig = ed.current.rig !== null;
    const frame = a ? Math.round(ed.time * a.fps) : 0;
    $('tl-play').innerHTML = ed.playing ? '❚❚ Pause <kbd>Space</kbd>' : '▶ Play <kbd>Space</kbd>';
    $('tl-time').textContent = a ? `${ed.time.toFixed(2)} / ${a.duration.toFixed(2)} s · frame ${frame + 1}/${Math.max(1, Math.round(a.duration * a.fps))}` : 'no animation yet: set a key or pick a preset';
    for (const id of ['tl-play', 'tl-key', 'tl-motion', 'tl-fps', 'tl-duration', 'tl-loop']) $<HTMLInputElement>(id).disabled = !hasRig;
    const sel = ed.selectedKey;
    const selected = a && sel && hasKey(a, sel) ? sel : null;
    $<HTMLButtonElement>('tl-delete').disabled = !a || !(selected || hasKey(a, { time: ed.time, bone: null }));
    const easing = $<HTMLSelectElement>('tl-easing');
    easing.disabled = !selected;
    if (a && selected) easing.value = easingAt(a, selected) ?? 'linear';
    if (a && document.activeElement !== $('tl-fps')) $<HTMLInputElement>('tl-fps').value = String(a.fps);
    if (a && document.activeElement !== $('tl-duration')) $<HTMLInputElement>('tl-duration').value = String(a.duration);
    $<HTMLInputElement>('tl-loop').checked = a ? a.loop : true;
    this.draw();
  }

  private draw(): void {
    const ed = this.editor;
    const a = ed.current.animation;
    const rows = this.rows();
    const targets = this.targetRows();
    const width = this.canvas.clientWidth;
    const height = rulerHeight + rowHeight * (1 + rows.length + targets.length) + 2;
    const dpr = window.devicePixelRatio || 1;
    const key = `${width}|${height}|${dpr}|${ed.time}|${JSON.stringify(ed.selectedKey)}|${a ? a.duration + ':' + a.fps : ''}`;
    if (key === this.last && a === this.drawnAnimation) return;
    this.last = key;
    this.drawnAnimation = a;
    this.canvas.style.height = `${height}px`;
    this.canvas.width = Math.max(1, Math.round(width * dpr));
    this.canvas.height = Math.round(height * dpr);
    const g = this.g;
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, width, height);
    g.font = '11px system-ui, sans-serif';
    g.textBaseline = 'middle';
    const duration = a?.duration ?? 2;
    const fps = a?.fps ?? 24;
    // Ruler: a tick per frame when they are far enough apart, a labelled tick per second (or half).
    const pxPerSecond = (width - labelWidth - rightPad) / duration;
    g.fillStyle = '#f4f3ef';
    g.fillRect(0, 0, width, rulerHeight);
    g.strokeStyle = '#d8d5ce';
    g.beginPath();
    if (pxPerSecond / fps >= 4) {
      for (let f = 0; f <= duration * fps; f++) {
        const x = Math.round(this.xOf(f / fps, width, duration)) + 0.5;
        g.moveTo(x, rulerHeight - 4);
        g.lineTo(x, rulerHeight);
      }
    }
    g.stroke();
    const step = pxPerSecond > 120 ? 0.25 : pxPerSecond > 50 ? 0.5 : pxPerSecond > 20 ? 1 : 5;
    g.fillStyle = '#6b7280';
    for (let t = 0; t <= duration + 1e-9; t += step) {
      const x = this.xOf(t, width, duration);
      g.fillRect(Math.round(x), 4, 1, rulerHeight - 4);
      g.fillText(`${+t.toFixed(2)}s`, x + 3, 8);
    }
    // Rows.
    const labels = ['All keys', ...rows.map((b) => `bone ${b}`), ...targets.map((t) => t.label)];
    labels.forEach((label, i) => {
      const y = rulerHeight + i * rowHeight;
      g.fillStyle = i % 2 ? '#fbfaf8' : '#ffffff';
      g.fillRect(0, y, width, rowHeight);
      g.fillStyle = i === 0 ? '#22252b' : '#6b7280';
      g.fillText(label, 8, y + rowHeight / 2);
    });
    if (a) {
      this.diamonds(allKeyTimes(a), 0, null, width, duration);
      rows.forEach((bone, i) => this.diamonds(a.rotations.find((t) => t.bone === bone)!.keys.map((k) => k.time), i + 1, bone, width, duration));
      targets.forEach((t, i) => this.diamonds(t.times, rows.length + 1 + i, null, width, duration));
    }
    // Playhead.
    const x = Math.round(this.xOf(ed.time, width, duration)) + 0.5;
    g.strokeStyle = '#e63946';
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(x, 0);
    g.lineTo(x, height);
    g.stroke();
    g.lineWidth = 1;
  }

  private drawnAnimation: unknown = null;

  private diamonds(times: number[], row: number, bone: number | null, width: number, duration: number): void {
    const g = this.g;
    const sel = this.editor.selectedKey;
    const y = rulerHeight + row * rowHeight + rowHeight / 2;
    for (const t of times) {
      const x = this.xOf(t, width, duration);
      const selected = sel !== null && Math.abs(sel.time - t) < 1e-6 && (sel.bone === bone || sel.bone === null);
      g.beginPath();
      g.moveTo(x, y - 5);
      g.lineTo(x + 5, y);
      g.lineTo(x, y + 5);
      g.lineTo(x - 5, y);
      g.closePath();
      g.fillStyle = selected ? '#ff006e' : row === 0 ? '#1d3557' : '#457b9d';
      g.fill();
      g.strokeStyle = '#fff';
      g.stroke();
    }
  }
}
