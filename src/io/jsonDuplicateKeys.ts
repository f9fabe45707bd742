/**
 * JSON.parse keeps the last of two equal keys in one object without a word: `"speedKn": 5, …,
 * "speedKn": 50` would load as 50. This scan of text that JSON.parse has accepted finds the first
 * key given twice in one object (equal after unescaping, as JSON.parse compares them) and names its path.
 */

type Frame =
  | { kind: 'object'; keys: Set<string>; key: string; wantKey: boolean }
  | { kind: 'array'; index: number };

function pathOf(stack: readonly Frame[], key: string): string {
  let s = '';
  for (const f of stack.slice(0, -1)) s += f.kind === 'array' ? `[${f.index}]` : s ? `.${f.key}` : f.key;
  return s ? `${s}.${key}` : key;
}

/** The end (index of the closing quote) of the string whose opening quote is at `start`. */
function stringEnd(text: string, start: number): number {
  let j = text.indexOf('"', start + 1);
  for (;;) {
    let backslashes = 0;
    while (text.charCodeAt(j - 1 - backslashes) === 0x5c) backslashes++;
    if (backslashes % 2 === 0) return j;
    j = text.indexOf('"', j + 1);
  }
}

/** `path: …` for the first key given twice in one object of valid JSON `text`, or null. */
export function duplicateKeyIssue(text: string): string | null {
  const stack: Frame[] = [];
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c === 0x22) {
      const end = stringEnd(text, i);
      const top = stack[stack.length - 1];
      if (top?.kind === 'object' && top.wantKey) {
        const raw = text.slice(i, end + 1);
        const key = raw.includes('\\') ? (JSON.parse(raw) as string) : raw.slice(1, -1);
        if (top.keys.has(key))
          return `${pathOf(stack, key)}: is given twice in one object (JSON would keep only the last, silently): give it once`;
        top.keys.add(key);
        top.key = key;
        top.wantKey = false;
      }
      i = end;
    } else if (c === 0x7b) stack.push({ kind: 'object', keys: new Set(), key: '', wantKey: true });
    else if (c === 0x5b) stack.push({ kind: 'array', index: 0 });
    else if (c === 0x7d || c === 0x5d) stack.pop();
    else if (c === 0x2c) {
      const top = stack[stack.length - 1];
      if (top?.kind === 'object') top.wantKey = true;
      else if (top) top.index++;
    }
  }
  return null;
}
