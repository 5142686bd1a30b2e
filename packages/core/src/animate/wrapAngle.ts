/**
 * Wraps an angle (radians) into (−π, π]: the short way round between two directions.
 * @example wrapAngle((10 - 350) * Math.PI / 180) // +20° in radians
 */
export function wrapAngle(angle: number): number {
  const turn = 2 * Math.PI;
  let a = angle - turn * Math.floor(angle / turn); // [0, 2π)
  if (a > Math.PI) a -= turn;
  return a;
}
