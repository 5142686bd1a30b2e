// A picture of separate pieces for the CLI's piece flags, written once per test file.
import { paintShapes } from '../../core/test/helpers/paintShapes.ts';
import { writePng } from './cliHarness.ts';

/** Writes `blobs.png` into `folder`: a large blob, a smaller one and a speck (200 × 200); returns its path. */
export function writeBlobs(folder: string): Promise<string> {
  const picture = paintShapes({ width: 200, height: 200, capsules: [[60, 40, 60, 160, 25], [150, 60, 150, 140, 12], [180, 185, 180, 185, 2]] });
  return writePng(folder, 'blobs.png', picture);
}
