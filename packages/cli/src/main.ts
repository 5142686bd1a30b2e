import { isHoneError } from '@hone/core';
import { runRig } from './commands/rig.ts';
import { runPick } from './commands/pick.ts';
import { runPose } from './commands/pose.ts';
import { runBench } from './commands/bench.ts';
import { runExport } from './commands/export.ts';
import { runProject } from './commands/project.ts';
import { helpText, commandHelp } from './commands/help.ts';
import { CliError, type Output } from './output.ts';

const commands: Record<string, (args: string[], out: Output) => Promise<void>> = {
  rig: runRig,
  pick: runPick,
  pose: runPose,
  bench: runBench,
  export: runExport,
  project: runProject,
};

/**
 * Runs one `hone` command line and returns the exit code: 0 on success, 1 for a user's mistake or a
 * bad file (one line on stderr, no stack), 2 for an unexpected failure (with its stack).
 */
export async function main(argv: string[], out: Output = processOutput): Promise<number> {
  const [name, ...rest] = argv;
  if (name === undefined || name === '--help' || name === '-h' || name === 'help') {
    out.stdout(helpText);
    return name === undefined ? 1 : 0;
  }
  if (name === '--version' || name === '-v') {
    out.stdout('hone 0.1.0\n');
    return 0;
  }
  const command = commands[name];
  if (!command) {
    out.stderr(`hone: unknown command "${name}" (try: hone --help)\n`);
    return 1;
  }
  if (rest.includes('--help') || rest.includes('-h')) {
    out.stdout(commandHelp[name]);
    return 0;
  }
  try {
    await command(rest, out);
    return 0;
  } catch (error) {
    if (error instanceof CliError) {
      out.stderr(`hone ${name}: ${error.subject ? `${error.subject}: ` : ''}${error.message}${error.code ? ` [${error.code}]` : ''}\n`);
      return 1;
    }
    if (isHoneError(error)) {
      out.stderr(`hone ${name}: ${error.message} [${error.code}]\n`);
      return 1;
    }
    out.stderr(`hone ${name}: unexpected failure\n${(error as Error)?.stack ?? String(error)}\n`);
    return 2;
  }
}

const processOutput: Output = {
  stdout: (text) => void process.stdout.write(text),
  stderr: (text) => void process.stderr.write(text),
};
