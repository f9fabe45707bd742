/** What both CLIs share: reading the scenario file, and turning any error into a message and exit code 2. */
import { ScenarioError, type Scenario } from '../io/scenario';
import { scenarioFromBytes } from '../io/scenarioBytes';
import { MAX_CLI_FILE_BYTES } from '../io/scenarioLimits';
import { UsageError } from './args';
import { readInputBytes } from './readInput';

/**
 * Reads (at most MAX_CLI_FILE_BYTES, whatever the file is) and validates a scenario file with the
 * page's own loader (io/scenarioBytes.ts); a missing or unreadable file is a UsageError.
 */
export function readScenarioFile(file: string): Scenario {
  const r = scenarioFromBytes(readInputBytes(file, MAX_CLI_FILE_BYTES));
  if (!r.ok) throw new ScenarioError(r.issues);
  return r.scenario;
}

function report(name: string, usage: string, e: unknown): number {
  if (e instanceof UsageError) process.stderr.write(`${name}: ${e.message}\n${usage}\n`);
  else if (e instanceof ScenarioError)
    process.stderr.write(`${name}: invalid scenario:\n  ${e.issues.join('\n  ')}\n`);
  else process.stderr.write(`${name}: ${(e as Error).message}\n`);
  return 2;
}

/** Runs `main`; errors go to stderr as `name: message` (with the usage for bad flags), exit code 2. */
export function runCli(name: string, usage: string, main: () => number): number {
  try {
    return main();
  } catch (e) {
    return report(name, usage, e);
  }
}

/** `runCli` for a main that runs asynchronously (streams its output, answers Ctrl-C). */
export async function runCliAsync(name: string, usage: string, main: () => Promise<number>): Promise<number> {
  try {
    return await main();
  } catch (e) {
    return report(name, usage, e);
  }
}
