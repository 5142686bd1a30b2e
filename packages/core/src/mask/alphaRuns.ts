import type { Picture } from '../types.ts';
import { pushRun, type RunList } from './pushRun.ts';

const littleEndian = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;

/**
 * The runs of pixels more opaque than half (alpha > 127), found in one read-only pass.
 * @example maskOfLargestPiece(alphaRuns(sprite), sprite.width, sprite.height)
 */
export function alphaRuns(picture: Picture): RunList {
  const { width, height, data } = picture;
  let runs = new Int32Array(4 * 256);
  let runCount = 0;
  if (littleEndian && data.byteOffset % 4 === 0) {
    // Signed words: the sign bit is the top bit of alpha, so a negative word is an opaque pixel.
    const words = new Int32Array(data.buffer, data.byteOffset, width * height);
    for (let y = 0; y < height; y++) {
      const row = y * width;
      const end = row + width;
      let i = row;
      while (i < end) {
        // Eight words at a time first: all transparent when no sign bit is set in their OR, all opaque when it is in their AND.
        while (i + 8 <= end && (words[i] | words[i + 1] | words[i + 2] | words[i + 3] | words[i + 4] | words[i + 5] | words[i + 6] | words[i + 7]) >= 0) i += 8;
        while (i < end && words[i] >= 0) i++;
        if (i === end) break;
        const start = i;
        while (i + 8 <= end && (words[i] & words[i + 1] & words[i + 2] & words[i + 3] & words[i + 4] & words[i + 5] & words[i + 6] & words[i + 7]) < 0) i += 8;
        while (i < end && words[i] < 0) i++;
        runs = pushRun(runs, runCount++, y, start - row, i - row);
      }
    }
    return { runs, runCount };
  }
  for (let y = 0; y < height; y++) {
    const row = y * width;
    let x = 0;
    while (x < width) {
      while (x < width && data[4 * (row + x) + 3] < 128) x++;
      if (x === width) break;
      const start = x;
      while (x < width && data[4 * (row + x) + 3] >= 128) x++;
      runs = pushRun(runs, runCount++, y, start, x);
    }
  }
  return { runs, runCount };
}
