// The command line as a library, for in-process tests and scripts.
export { main } from './main.ts';
export type { Output } from './output.ts';
