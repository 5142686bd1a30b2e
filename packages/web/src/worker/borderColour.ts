/** The median colour of a picture's border pixels (RGB 0..255): the paper or backdrop colour. */
export function borderColour(data: Uint8ClampedArray | Uint8Array, width: number, height: number): [number, number, number] {
  const r: number[] = [], g: number[] = [], b: number[] = [];
  const add = (x: number, y: number) => {
    const i = 4 * (y * width + x);
    r.push(data[i]);
    g.push(data[i + 1]);
    b.push(data[i + 2]);
  };
  for (let x = 0; x < width; x++) {
    add(x, 0);
    add(x, height - 1);
  }
  for (let y = 1; y < height - 1; y++) {
    add(0, y);
    add(width - 1, y);
  }
  const median = (v: number[]) => v.sort((p, q) => p - q)[v.length >> 1] ?? 255;
  return [median(r), median(g), median(b)];
}
