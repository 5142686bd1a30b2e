/** `hone --help`. */
export const helpText = `hone — one picture of a 2D character becomes a puppet.

Usage:
  hone rig <picture|stroke.json> [-o rig.json] [--detail D] [--no-bends] [--holes] [--loop-cut X,Y ...]
           [--pieces [--min-piece-area F]]
      Find the contour, CDT, chordal axis and skeleton; print (or write) hone-rig JSON.
      --holes honours holes (the skeleton loops round them; each loop is cut where it is thinnest, or at
      --loop-cut); --pieces keeps every piece above F (default 0.02) of the largest, each with its skeleton.
  hone pick <rig.json> --at X,Y
      Which part a click at X,Y moves: {bone, pivot, tip, triangles, fallback}.
  hone pose <picture> --at X,Y --rotate DEG -o out.png [--smooth] [--mesh-out mesh.json] [--detail D] [--no-bends]
      The picture with the part picked at X,Y turned DEG degrees (clockwise on screen) about its pivot:
      rigid as in the paper, or --smooth (skinned refined mesh, children carried).
  hone pose <picture> --ik X,Y:TX,TY -o out.png [--mesh-out mesh.json]
      Inverse kinematics: the limb end nearest X,Y dragged to TX,TY.
  hone pose <picture> --drag X,Y:TX,TY [--pin X,Y ...] -o out.png [--mesh-out mesh.json]
      ARAP: the point at X,Y dragged to TX,TY, the pins held (default pin: the root joint).
  hone export <picture|project.hone.json> --format gif|apng|png-sequence|spritesheet|gltf -o OUT [--motion wave|walk|jump|sway] [--fps N] [--duration S] [--size WxH] [--background #rrggbb|transparent] [--deformation auto|smooth|rigid]
      Animate the character (a motion preset, default wave, or the project's animation) and write it; -o walk.png with spritesheet also writes walk.json, png-sequence writes OUT-0001.png...; Ctrl+C cancels.
  hone project <picture> -o char.hone.json [--motion wave|walk|jump|sway] [--detail D] [--no-bends]
      Make a project file (picture, settings, animation) that export and the editor open.
  hone bench <pictures...> [--runs N]
      Median milliseconds per pipeline stage and the sizes built, as JSON.

Every pose also takes --holes.
Pictures: png, jpg, gif, webp, up to 4096×4096 pixels. Stroke files: {"points": [[x, y], ...]}.
Coordinates are picture pixels, origin top-left, y down. --detail in [0, 1] (default 0.5).
Errors print one line "hone <command>: <file>: <problem> [CODE]" and exit with status 1.
`;

/** Per-command help, shown by `hone <command> --help`: its usage lines and their indented descriptions. */
export const commandHelp: Record<string, string> = Object.fromEntries(
  ['rig', 'pick', 'pose', 'export', 'project', 'bench'].map((name) => {
    const lines: string[] = [];
    let inside = false;
    for (const line of helpText.split('\n')) {
      if (line.startsWith('  hone ')) inside = line.startsWith(`  hone ${name} `);
      else if (!line.startsWith('      ')) inside = false;
      if (inside) lines.push(line);
    }
    return [name, `${lines.join('\n')}\n`];
  }),
);
