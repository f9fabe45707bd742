/**
 * Loading a study file: bytes → text → JSON (a key given twice refused) → the schema → its
 * scenario (inline, or a file read through `readScenario`, which the CLI resolves against the study
 * file's folder) → one checked scenario per variant (the variant's `traffic` fields over the
 * scenario's, its `environment` in place of the scenario's), each with the scenario loader's own
 * rules. Every problem names its field: `variants[1] ("+30 %"): traffic.count: must be ≤ …`.
 * Pure: no Node, no DOM.
 */
import {
  ScenarioError,
  parseScenarioJson,
  schemaIssueLines,
  validateScenario,
  type Scenario,
} from '../scenario';
import { jsonPrecheckIssue } from '../jsonPrecheck';
import { decodeScenarioBytes } from '../scenarioText';
import { studySchema, type StudyFile } from './studySchema';

/** A study that failed validation; `issues` names each field, one line each. */
export class StudyError extends Error {
  constructor(readonly issues: readonly string[]) {
    super(issues.join('\n'));
    this.name = 'StudyError';
  }
}

export interface StudyVariantRun {
  readonly name: string;
  /** The variant's scenario, checked; its `traffic.seed` is replaced run by run. */
  readonly scenario: Scenario;
}

export interface LoadedStudy {
  readonly file: StudyFile;
  /** The scenario as the study gives it (a path's file parsed), before any variant. */
  readonly scenarioData: Record<string, unknown>;
  readonly variants: readonly StudyVariantRun[];
}

/** JSON text from bytes the scenario loader's way; throws StudyError prefixed with `where`. */
function jsonFrom(bytes: Uint8Array, where: string): unknown {
  const prefix = (issues: readonly string[]) => issues.map((i) => `${where}${i}`);
  if (bytes.length === 0) throw new StudyError(prefix(['(file): is empty']));
  const decoded = decodeScenarioBytes(bytes);
  if (!decoded.ok) throw new StudyError(prefix([decoded.issue]));
  try {
    const data = parseScenarioJson(decoded.text);
    const tooBig = jsonPrecheckIssue(data);
    if (tooBig) throw new ScenarioError([tooBig]);
    return data;
  } catch (e) {
    if (e instanceof ScenarioError) throw new StudyError(prefix(e.issues));
    throw e;
  }
}

const isObject = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

/** The scenario of run `run` (0-based) of a variant: its traffic drawn with seed firstSeed + run. */
export function runScenario(study: LoadedStudy, variant: number, run: number): Scenario {
  const s = study.variants[variant].scenario;
  return { ...s, traffic: { ...s.traffic!, seed: study.file.firstSeed + run } };
}

/**
 * Loads and checks a study. `readScenario(path)` gives a scenario file's bytes (throwing a
 * StudyError or a UsageError of its own when it cannot). Throws StudyError.
 */
export function loadStudy(bytes: Uint8Array, readScenario: (path: string) => Uint8Array): LoadedStudy {
  const data = jsonFrom(bytes, '');
  const r = studySchema.safeParse(data, { reportInput: true });
  if (!r.success) throw new StudyError(schemaIssueLines(r.error.issues));
  const file = r.data;
  const where = typeof file.scenario === 'string' ? `scenario (${file.scenario}): ` : 'scenario.';
  const raw =
    typeof file.scenario === 'string' ? jsonFrom(readScenario(file.scenario), where) : file.scenario;
  if (!isObject(raw)) throw new StudyError([`${where}(top level): must be a scenario object {…}`]);
  if (!isObject(raw.traffic))
    throw new StudyError([
      `${typeof file.scenario === 'string' ? where : 'scenario.'}traffic: must be given (a study's runs differ by its traffic seed)`,
    ]);
  const withSeed = (traffic: Record<string, unknown>) => ({ ...traffic, seed: file.firstSeed });
  try {
    validateScenario({ ...raw, traffic: withSeed(raw.traffic) });
  } catch (e) {
    if (e instanceof ScenarioError) throw new StudyError(e.issues.map((i) => `${where}${i}`));
    throw e;
  }
  const variants = file.variants.map((v, k) => {
    const merged: Record<string, unknown> = {
      ...raw,
      traffic: withSeed({ ...(raw.traffic as Record<string, unknown>), ...(v.traffic ?? {}) }),
      ...(v.environment ? { environment: v.environment } : {}),
    };
    // the scenario itself passed above: what fails now is the variant's
    const label = `variants[${k}] ("${v.name}"): `;
    let scenario: Scenario;
    try {
      scenario = validateScenario(merged);
    } catch (e) {
      if (e instanceof ScenarioError) throw new StudyError(e.issues.map((i) => `${label}${i}`));
      throw e;
    }
    if (file.durationS < scenario.dtS)
      throw new StudyError([
        `durationS: must be at least one step, dtS = ${scenario.dtS} s (got ${file.durationS})`,
      ]);
    return { name: v.name, scenario };
  });
  return { file, scenarioData: raw, variants };
}
