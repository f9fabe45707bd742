/** Tiny flag parser shared by the CLIs: positional args and `--flag value` / `--flag=value`. */
export class UsageError extends Error {}

export interface ParsedArgs {
  positional: string[];
  /** The last value of each flag given. */
  flags: Map<string, string | true>;
  /** Every value of each repeatable flag, in order. */
  lists: Map<string, string[]>;
}

export function parseArgs(
  argv: readonly string[],
  valued: readonly string[],
  boolean: readonly string[] = [],
  repeatable: readonly string[] = [],
): ParsedArgs {
  const positional: string[] = [];
  const flags = new Map<string, string | true>();
  const lists = new Map<string, string[]>();
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (!a.startsWith('--')) {
      positional.push(a);
      continue;
    }
    const eq = a.indexOf('=');
    const name = eq > 0 ? a.slice(2, eq) : a.slice(2);
    if (boolean.includes(name)) {
      flags.set(name, true);
    } else if (valued.includes(name) || repeatable.includes(name)) {
      const value = eq > 0 ? a.slice(eq + 1) : argv[++i];
      if (value === undefined || value === '') throw new UsageError(`--${name} needs a value`);
      flags.set(name, value);
      if (repeatable.includes(name)) lists.set(name, [...(lists.get(name) ?? []), value]);
    } else {
      throw new UsageError(`unknown flag --${name}`);
    }
  }
  return { positional, flags, lists };
}

export function numberFlag(args: ParsedArgs, name: string): number | undefined {
  const v = args.flags.get(name);
  if (v === undefined) return undefined;
  const n = typeof v === 'string' ? Number(v) : NaN;
  if (!Number.isFinite(n)) throw new UsageError(`--${name}: must be a number (got ${String(v)})`);
  return n;
}
