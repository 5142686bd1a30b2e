import { describe, it, expect } from 'vitest';
import { HoneError, isHoneError } from '../../src/errors.ts';
describe('HoneError', () => {
  it('carries its code', () => {
    const e = new HoneError('NO_FOREGROUND', 'x');
    expect(isHoneError(e)).toBe(true);
    expect(e.code).toBe('NO_FOREGROUND');
  });
});
