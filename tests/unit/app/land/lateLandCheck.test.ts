import { describe, expect, it } from 'vitest';

import { uncheckedLoad, undoTarget } from '../../../../src/app/land/lateLandCheck';

describe('a load undone when the coastline index finds a start on land', () => {
  it('goes back to before itself when the load it was applied over was answered on water', () => {
    const a = uncheckedLoad('before A', null, null);
    const b = uncheckedLoad('before B', null, a);
    a.answered = true; // on water
    b.answered = b.onLand = true;
    expect(undoTarget(b).before).toBe('before B');
  });

  it('goes back past every earlier unanswered load that was then found on land too', () => {
    const a = uncheckedLoad('before A', null, null);
    const b = uncheckedLoad('before B', null, a);
    const c = uncheckedLoad('before C', null, b);
    a.answered = a.onLand = true;
    b.answered = b.onLand = true;
    c.answered = c.onLand = true;
    expect(undoTarget(c).before).toBe('before A');
    // only the unbroken run of refused loads: a water answer in between stops the walk
    b.onLand = false;
    expect(undoTarget(c).before).toBe('before C');
  });

  it('does not chain onto a load that had been answered before it came', () => {
    const a = uncheckedLoad('before A', null, null);
    a.answered = a.onLand = true; // undone already: "before B" is what A went back to
    const b = uncheckedLoad('before B', null, a);
    b.onLand = true;
    expect(b.over).toBeNull();
    expect(undoTarget(b).before).toBe('before B');
  });
});
