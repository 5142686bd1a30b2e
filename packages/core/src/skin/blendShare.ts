/**
 * A bone's share of its turn at distance `rho` from its pivot: 0 up to `inner` (ρ0), 1 from `outer` (ρ1) on,
 * a smoothstep in log ρ between.
 *
 * The share depends on the distance alone, so its gradient is radial about the pivot and the angle blend
 * (a twist) keeps areas exactly; in log ρ the twist's shear ρ·∂share/∂ρ is the same at every radius (a ramp
 * linear in ρ shears the far side most): at most 1.5·turn / ln(ρ1/ρ0).
 * @param rho Distance from the pivot, pixels.
 * @param inner ρ0, pixels (> 0).
 * @param outer ρ1, pixels (> ρ0).
 * @returns The share in [0, 1].
 * @example blendShare(30, 20, 40) // 0.5-ish: half way in log ρ is √(20·40) ≈ 28.3
 */
export function blendShare(rho: number, inner: number, outer: number): number {
  if (rho <= inner) return 0;
  if (rho >= outer) return 1;
  const u = Math.log(rho / inner) / Math.log(outer / inner);
  return u * u * (3 - 2 * u);
}
