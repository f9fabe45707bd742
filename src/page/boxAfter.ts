/** A new empty box placed right after `anchor` (so of several boxes after one anchor, the last made comes first). */
export function boxAfter(anchor: HTMLElement): HTMLElement {
  const box = document.createElement('div');
  anchor.after(box);
  return box;
}
