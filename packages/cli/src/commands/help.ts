/** `hone --help`. */
export const helpText = `hone — one picture of a 2D character becomes a puppet.

Usage:
  hone rig <picture|stroke.json> [-o rig.json] [--detail D] [--no-bends] [--no-holes] [--loop-cut X,Y ...]
           [--no-open-contacts] [--pieces [--min-piece-area F]] [--cuts cuts.json] [--no-inner-lines]
      Find the contour, CDT, chordal axis and skeleton; print (or write) hone-rig JSON.
      --cuts slits the mesh along each stroke of cuts.json ([[[x, y], ...], ...]), so the part it outlines
      (an arm drawn over the body) becomes a limb of its own; the lines drawn inside a drawing's outline are
      used as cuts too unless --no-inner-lines.
      Holes are honoured (the skeleton loops round them; each loop is cut where it is thinnest, or at
      --loop-cut), except that a small hole where two parts touch (a hand against a leg) is opened into
      the outline, so each part keeps its own limb (--no-open-contacts keeps it a hole); --no-holes fills
      them (the paper's outer-contour-only CDT); --pieces keeps every piece above F (default 0.02) of the
      largest, each with its skeleton.
  hone pick <rig.json> --at X,Y
      Which part a click at X,Y moves: {bone, pivot, tip, triangles, fallback}.
  hone pose <picture> --at X,Y --rotate DEG -o out.png [--smooth|--jointed] [--mesh-out mesh.json] [--detail D] [--no-bends]
           [--cuts cuts.json] [--no-inner-lines] [--behind]
      The picture with the part picked at X,Y turned DEG degrees (clockwise on screen) about its pivot:
      rigid as in the paper, --smooth (skinned refined mesh, children carried) or --jointed (parts follow
      their bones exactly, the joints' seams bend by ARAP). With --cuts (or inner
      lines) a cut part turns in front of the body (--behind: behind it), the body filled in where it was.
  hone pose <picture> --pieces --at X,Y --rotate DEG -o out.png [--min-piece-area F] [--attach P:BONE ...|auto]
      Every piece rigged: the piece under X,Y turns (the paper's pick on its own skeleton), the others stay;
      --attach hangs piece P (1 = largest after the main piece) on bone BONE of the main piece (numbers as in
      rig --pieces), auto: every piece on the main piece's bone nearest its centroid; attached pieces follow.
  hone pose <picture> --ik X,Y:TX,TY -o out.png [--mesh-out mesh.json]
      Inverse kinematics: the limb end nearest X,Y dragged to TX,TY.
  hone pose <picture> --drag X,Y:TX,TY [--pin X,Y ...] -o out.png [--mesh-out mesh.json]
      ARAP: the point at X,Y dragged to TX,TY, the pins held (default pin: the root joint).
  hone export <picture|project.hone.json> --format gif|apng|png-sequence|spritesheet|gltf -o OUT [--motion wave|walk|jump|sway] [--fps N] [--duration S] [--size WxH] [--background #rrggbb|transparent] [--deformation auto|smooth|rigid|jointed]
      Animate the character (a motion preset, default wave, or the project's animation) and write it; -o walk.png with spritesheet also writes walk.json, png-sequence writes OUT-0001.png...; Ctrl+C cancels.
  hone project <picture|project> -o char.hone.json [--motion wave|walk|jump|sway] [--detail D] [--no-bends]
           [--holes|--no-holes] [--pieces [--min-piece-area F]] [--cuts cuts.json] [--no-inner-lines]
      Make a project file (picture, settings, animation) that export and the editor open; from a project,
      re-save it keeping every field (limits, pins, cuts, skeleton edits, attachments), the flags changing
      only what they name.
  hone bench <pictures...> [--runs N]
      Median milliseconds per pipeline stage and the sizes built, as JSON.

Every pose also takes --no-holes, --no-open-contacts, --cuts cuts.json and --no-inner-lines.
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
