import { describe, expect, it } from 'vitest';
import { actionOf } from '../src/ui/shortcuts.ts';

const key = (k: string, mods: Partial<Record<'ctrlKey' | 'metaKey' | 'shiftKey' | 'altKey', boolean>> = {}) =>
  actionOf({ key: k, ctrlKey: false, metaKey: false, shiftKey: false, altKey: false, ...mods });

describe('keyboard shortcuts', () => {
  it('maps undo and the three redo chords', () => {
    expect(key('z', { ctrlKey: true })).toBe('undo');
    expect(key('Z', { ctrlKey: true, shiftKey: true })).toBe('redo');
    expect(key('y', { ctrlKey: true })).toBe('redo');
    expect(key('z', { metaKey: true })).toBe('undo');
  });
  it('maps single keys and ignores the rest', () => {
    expect(key('v')).toBe('tool-pose');
    expect(key('p')).toBe('tool-pen');
    expect(key('i')).toBe('tool-ik');
    expect(key('a')).toBe('tool-arap');
    expect(key('g')).toBe('set-root');
    expect(key('k')).toBe('toggle-rigid');
    expect(key('r')).toBe('reset');
    expect(key('Escape')).toBe('cancel');
    expect(key('3')).toBe('layer-axis');
    expect(key('r', { ctrlKey: true })).toBeNull();
    expect(key('x')).toBeNull();
  });
});
