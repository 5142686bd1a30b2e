/** What a key press asks for; the key bindings shown in the page are these. */
export type Action =
  | 'undo' | 'redo' | 'reset' | 'open' | 'tool-pose' | 'tool-pen' | 'tool-ik' | 'tool-arap' | 'set-root' | 'toggle-rigid' | 'cancel'
  | 'layer-contour' | 'layer-triangles' | 'layer-axis' | 'layer-skeleton' | 'detail-down' | 'detail-up'
  | 'play' | 'loop' | 'set-key' | 'delete-key' | 'frame-back' | 'frame-next' | 'save' | 'export' | 'tool-skeleton'
  | 'tool-cut' | 'part-front' | 'part-back';

/** Maps a key event to an action (null: not ours). */
export function actionOf(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'shiftKey' | 'altKey'>): Action | null {
  const mod = e.ctrlKey || e.metaKey;
  const key = e.key.toLowerCase();
  if (mod && key === 'z') return e.shiftKey ? 'redo' : 'undo';
  if (mod && key === 'y') return 'redo';
  if (mod && key === 's') return 'save';
  if (mod || e.altKey) return null;
  switch (key) {
    case 'escape': return 'cancel';
    case 'o': return 'open';
    case 'v': return 'tool-pose';
    case 'p': return 'tool-pen';
    case 'i': return 'tool-ik';
    case 'a': return 'tool-arap';
    case 'b': return 'tool-skeleton';
    case 'c': return 'tool-cut';
    case 'g': return 'set-root';
    case 'k': return 'toggle-rigid';
    case 'r': return 'reset';
    case '1': return 'layer-contour';
    case '2': return 'layer-triangles';
    case '3': return 'layer-axis';
    case '4': return 'layer-skeleton';
    case '[': return 'detail-down';
    case ']': return 'detail-up';
    case ' ': return 'play';
    case 'l': return 'loop';
    case 's': return 'set-key';
    case 'delete': case 'backspace': return 'delete-key';
    case ',': return 'frame-back';
    case '.': return 'frame-next';
    case 'e': return 'export';
    default: return null;
  }
}
