#!/usr/bin/env node
// Starts the editor's Vite dev server: PORT (default 5173), host 127.0.0.1 unless --host [address] is given.
import { createServer } from 'vite';
import { fileURLToPath } from 'node:url';

const args = process.argv.slice(2);
const hostAt = args.indexOf('--host');
const host = hostAt < 0 ? '127.0.0.1' : args[hostAt + 1] && !args[hostAt + 1].startsWith('-') ? args[hostAt + 1] : true;
const port = Number(process.env.PORT) || 5173;

const server = await createServer({
  configFile: fileURLToPath(new URL('../vite.config.ts', import.meta.url)),
  server: { port, host, strictPort: Boolean(process.env.PORT) },
});
await server.listen();
const urls = server.resolvedUrls;
const address = urls?.local[0] ?? urls?.network[0] ?? `http://${host === true ? 'localhost' : host}:${port}/`;
console.log(`Hone editor: ${address}`);
for (const url of urls?.network ?? []) if (url !== address) console.log(`  also at ${url}`);
