// `npm start`: installs what is needed on a fresh machine, then serves the editor on the bundled
// sample character (honours PORT; prints the address).
import { spawn } from 'node:child_process';
import { resolve } from 'node:path';
import { ensureInstalled, root } from './ensureInstalled.js';

ensureInstalled();
const child = spawn(process.execPath, [resolve(root, 'packages/web/scripts/start.js'), ...process.argv.slice(2)], {
  cwd: root,
  stdio: 'inherit',
});
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => child.kill(signal));
child.on('exit', (code) => process.exit(code ?? 0));
