/**
 * The one loader of a user's scenario file, from its bytes: the page's worker (scenarioFileCheck.ts)
 * and the CLI (cli/cliCommon.ts) both call it, so a file gets one verdict and one message wherever
 * it is opened. Bytes → text (scenarioText.ts: UTF-8, BOM dropped, UTF-16 by its BOM) → JSON (a key
 * given twice is refused) → the schema and rules (scenario.ts validateScenario, limits in
 * scenarioLimits.ts). Pure (no DOM, no Node), never throws: the result lists the problems.
 */
import { ScenarioError, parseScenarioJson, validateScenario, type Scenario } from './scenario';
import { decodeScenarioBytes } from './scenarioText';

export type LoadResult = { ok: true; scenario: Scenario } | { ok: false; issues: string[] };

export function scenarioFromBytes(
  bytes: Uint8Array,
  onPhase: (phase: 'parsing' | 'validating') => void = () => {},
): LoadResult {
  if (bytes.length === 0) return { ok: false, issues: ['(file): is empty'] };
  const decoded = decodeScenarioBytes(bytes);
  if (!decoded.ok) return { ok: false, issues: [decoded.issue] };
  try {
    onPhase('parsing');
    const data = parseScenarioJson(decoded.text);
    onPhase('validating');
    return { ok: true, scenario: validateScenario(data) };
  } catch (e) {
    if (e instanceof ScenarioError) return { ok: false, issues: [...e.issues] };
    return { ok: false, issues: [`(file): could not be checked: ${(e as Error).message}`] };
  }
}
