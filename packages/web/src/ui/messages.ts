import type { EditorError } from '../editor/PipelineService.ts';

/** A sentence for the page: what went wrong, in the user's words, and that nothing was lost. */
export function describeError(e: EditorError, what: string): string {
  const keep = ' Your current work is unchanged.';
  switch (e.code) {
    case 'NO_FOREGROUND':
      return `No character found in ${what}: the picture looks empty (one flat colour or fully transparent).${keep}`;
    case 'ALL_FOREGROUND':
      return `No character found in ${what}: nothing stands out from a background.${keep}`;
    case 'NO_SKELETON':
      return `No skeleton found in ${what}: the shape is too small or too thin.${keep}`;
    case 'TOO_FEW_POINTS':
      return `The outline is too short: draw a closed shape with the pen.${keep}`;
    case 'SELF_CROSSING_STROKE':
      return `The outline crosses itself: draw it without crossing.${keep}`;
    case 'NOT_A_PROJECT':
      return `${what} cannot be opened as a Hone project: ${e.message}.${keep}`;
    case 'NOTHING_TO_SAVE':
      return e.message;
    case 'NOT_A_PICTURE':
    case 'EMPTY_FILE':
    case 'PICTURE_TOO_LARGE':
      return `${e.message}${keep}`;
    default:
      return `Could not build a skeleton for ${what} (${e.code}): ${e.message}${keep}`;
  }
}
