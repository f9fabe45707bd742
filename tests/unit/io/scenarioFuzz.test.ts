/**
 * Fuzz: ≥ 10 000 generated scenario files and ≥ 10 000 generated form entries, each through the
 * path its users take (file text → loadScenario, as the CLI and the page's loader do; typed text →
 * checkForm, as the page's form does on every keystroke).
 * Asserts: nothing but a ScenarioError escapes; every problem names its field — with the file's
 * own names in a file, by its label on the page; every accepted scenario runs 100 steps with
 * finite state; and one set of rules: a form entry is accepted exactly when the same values,
 * written as a scenario file by hand, are accepted by the file loader (and give the same ships).
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { ScenarioError, buildWorld, loadScenario, type Scenario } from '../../../src/io/scenario';
import { FIELD_DEFS, validateField, type FieldId } from '../../../src/ui/form/fieldDefs';
import { checkForm, defFor, type FormContext } from '../../../src/ui/form/formCheck';

const FILE_FIELDS = new Set(
  'version name dtS durationS environment ships model type kPrime tPrime preset params lengthM breadthM speedKn rudder rateDegPerS maxDeg start latDeg lngDeg headingDeg rudderCommands atS deg'.split(
    ' ',
  ),
);

/** `ships[3].start.latDeg: …` → true when every named segment is a field of the file format. */
function namesAFileField(issue: string): boolean {
  if (/^(\(top level\)|not valid JSON): /.test(issue) || /^… and more problems/.test(issue)) return true;
  const m = /^([A-Za-z_]\w*(?:\[\d+\]|\.\w+)*): \S/.exec(issue);
  if (!m) return false;
  const segments = m[1].split(/[.[\]]+/).filter((x) => x !== '' && !/^\d+$/.test(x));
  return segments.every(
    (s, i) => FILE_FIELDS.has(s) || (segments[i - 1] === 'params' && i === segments.length - 1),
  );
}

function runsFinite(s: Scenario): void {
  const w = buildWorld(s);
  w.steps(100);
  for (let i = 0; i < w.shipCount; i++) {
    const snap = w.shipSnapshot(i);
    for (const k of [
      'latDeg',
      'lngDeg',
      'northM',
      'eastM',
      'headingDeg',
      'rotDegPerS',
      'rudderDeg',
      'speedKn',
    ] as const)
      expect(Number.isFinite(snap[k]), `${k} of ship ${i} after 100 steps: ${snap[k]}`).toBe(true);
  }
}

/** Accepted → runs finite; refused → a ScenarioError whose every line names a field. Anything else fails. */
function check(load: () => Scenario, namesField: (issue: string) => boolean): 'accepted' | 'refused' {
  let s: Scenario;
  try {
    s = load();
  } catch (e) {
    if (!(e instanceof ScenarioError)) throw e;
    expect(e.issues.length).toBeGreaterThan(0);
    for (const issue of e.issues) {
      expect(namesField(issue), issue).toBe(true);
      expect(issue, 'an internal name leaked').not.toMatch(/Rad\b|RadPerS|Mps\b|must be undefined/);
    }
    return 'refused';
  }
  runsFinite(s);
  return 'accepted';
}

// Values a hostile or careless file may hold, weighted towards the edges of each range.
const edgeNumber = fc.oneof(
  fc.constantFrom(
    0,
    -0,
    1,
    -1,
    0.05,
    0.001,
    0.0009,
    1e-6,
    5e-324,
    1e-9,
    35,
    70,
    89,
    90,
    180,
    360,
    361,
    600,
    1e7,
    1e9,
    1e308,
    -1e308,
  ),
  fc.double({ noNaN: true, noDefaultInfinity: true }),
  fc.double({ min: 0.01, max: 1000, noNaN: true }),
);
const junk = fc.oneof(
  fc.string({ maxLength: 5 }),
  fc.constant(null),
  fc.boolean(),
  fc.constant([]),
  fc.constant({}),
);
const hostile = fc.oneof(edgeNumber, junk);

// A sound ship (every field in range, breadth ≤ 0.6 L, T′·L/U well above the step) …
const soundShip = fc
  .record({
    name: fc.string({ minLength: 1, maxLength: 12 }),
    model: fc.oneof(
      {
        weight: 4,
        arbitrary: fc.record({
          type: fc.constant('nomoto'),
          kPrime: fc.double({ min: 0.1, max: 5, noNaN: true }),
          tPrime: fc.double({ min: 0.5, max: 10, noNaN: true }),
        }),
      },
      { weight: 1, arbitrary: fc.constant({ type: 'mmg', preset: 'KVLCC2' }) },
    ),
    lengthM: fc.double({ min: 20, max: 400, noNaN: true }),
    breadthRatio: fc.double({ min: 0.05, max: 0.6, noNaN: true }),
    speedKn: fc.double({ min: 1, max: 30, noNaN: true }),
    rudder: fc.record({
      rateDegPerS: fc.double({ min: 0.5, max: 10, noNaN: true }),
      maxDeg: fc.constantFrom(35, 45),
    }),
    start: fc.record({
      latDeg: fc.double({ min: -89, max: 89, noNaN: true }),
      lngDeg: fc.double({ min: -180, max: 180, noNaN: true }),
      headingDeg: fc.double({ min: -360, max: 360, noNaN: true }),
    }),
    rudderCommands: fc.array(
      fc.record({
        atS: fc.double({ min: 0, max: 10, noNaN: true }),
        deg: fc.double({ min: -35, max: 35, noNaN: true }),
      }),
      { maxLength: 4 },
    ),
  })
  .map(({ breadthRatio, ...s }) =>
    s.model.type === 'mmg'
      ? { ...s, lengthM: 320, breadthM: 58 }
      : { ...s, breadthM: breadthRatio * s.lengthM },
  );
// … then up to three of its fields (or nested fields) replaced by hostile values, or an unknown field added.
const FIELD_PATHS = [
  'name',
  'model',
  'model.type',
  'model.kPrime',
  'model.tPrime',
  'model.preset',
  'model.params',
  'lengthM',
  'breadthM',
  'speedKn',
  'rudder',
  'rudder.rateDegPerS',
  'rudder.maxDeg',
  'start',
  'start.latDeg',
  'start.lngDeg',
  'start.headingDeg',
  'rudderCommands',
  'colour',
];
const patchValue = fc.oneof(
  { weight: 4, arbitrary: hostile },
  {
    weight: 1,
    arbitrary: fc.constantFrom(
      'KVLCC2',
      '__proto__',
      'constructor',
      '=HYPERLINK("x")',
      '<img src=x onerror=alert(1)>',
      'x'.repeat(201),
    ),
  },
  { weight: 1, arbitrary: fc.dictionary(fc.constantFrom('lengthM', '__proto__', 'x', 'kt0'), edgeNumber) },
  { weight: 1, arbitrary: fc.array(fc.record({ atS: hostile, deg: hostile }), { maxLength: 3 }) },
);
function patch(obj: Record<string, unknown>, path: string, value: unknown): void {
  const keys = path.split('.');
  let o = obj;
  for (const k of keys.slice(0, -1)) {
    if (o[k] === null || typeof o[k] !== 'object') return;
    o = o[k] as Record<string, unknown>;
  }
  o[keys.at(-1)!] = value;
}
const shipArb = fc
  .tuple(
    soundShip,
    fc.oneof(
      { weight: 3, arbitrary: fc.constant([] as [string, unknown][]) },
      {
        weight: 1,
        arbitrary: fc.array(fc.tuple(fc.constantFrom(...FIELD_PATHS), patchValue), {
          minLength: 1,
          maxLength: 3,
        }),
      },
    ),
    fc.array(fc.constantFrom(...FIELD_PATHS)),
  )
  .map(([ship, patches, deletions]) => {
    const s = structuredClone(ship) as Record<string, unknown>;
    for (const [p, v] of patches) patch(s, p, structuredClone(v));
    if (deletions.length > 3) patch(s, deletions[0], undefined); // a missing field
    return s;
  });
const maybe = <T>(a: fc.Arbitrary<T>) => fc.option(a, { nil: undefined, freq: 8 });
const scenarioArb = fc.oneof(
  {
    weight: 30,
    arbitrary: fc.record(
      {
        version: fc.oneof({ weight: 19, arbitrary: fc.constant(1) }, { weight: 1, arbitrary: hostile }),
        name: maybe(
          fc.oneof({ weight: 5, arbitrary: fc.string({ maxLength: 10 }) }, { weight: 1, arbitrary: hostile }),
        ),
        dtS: maybe(
          fc.oneof(
            { weight: 8, arbitrary: fc.constantFrom(0.01, 0.05, 0.1) },
            { weight: 1, arbitrary: hostile },
          ),
        ),
        durationS: maybe(fc.oneof(fc.double({ min: 1, max: 1e4, noNaN: true }), hostile)),
        ships: fc.oneof(
          { weight: 19, arbitrary: fc.array(shipArb, { minLength: 1, maxLength: 3 }) },
          { weight: 1, arbitrary: hostile },
        ),
      },
      { requiredKeys: ['version', 'ships'] },
    ),
  },
  { weight: 1, arbitrary: hostile },
  { weight: 1, arbitrary: fc.constantFrom([1], 'text', 42, { ships: new Array(3).fill({}) }) },
);

describe('fuzz: scenario files and form values', () => {
  it(
    '10 000 scenario files: no throw escapes, every rejection names its field, every accepted one runs finite',
    { timeout: 300_000 },
    () => {
      const tally = { accepted: 0, refused: 0 };
      fc.assert(
        fc.property(scenarioArb, fc.integer({ min: 0, max: 19 }), (data, cut) => {
          const truncate = cut === 0;
          let text = JSON.stringify(data) ?? 'null';
          if (truncate) text = text.slice(0, Math.floor(text.length / 2)); // a broken file
          tally[check(() => loadScenario(text), namesAFileField)]++;
        }),
        { numRuns: 10_000, seed: 13 },
      );
      console.log('scenario files:', tally);
      // Both outcomes are exercised, not just one.
      expect(tally.accepted).toBeGreaterThan(500);
      expect(tally.refused).toBeGreaterThan(500);
    },
  );

  it(
    '10 000 form entries: form-accepted ⇔ file-accepted, every refusal at its field by its label, accepted ones run finite',
    { timeout: 300_000 },
    () => {
      // What a text means as a number (null: it is not one, and the form must refuse it). Decided
      // here case by case, not by the form's parser.
      type Entry = readonly [text: string, meant: number | null];
      const num = (x: number): Entry => [String(x), x];
      const typed = (def: (typeof FIELD_DEFS)[number]): fc.Arbitrary<Entry> => {
        const span = Math.min(def.max - def.min, 1e4);
        return fc.oneof(
          // in range and a little beyond on both sides (the bounds themselves included)
          {
            weight: 10,
            arbitrary: fc
              .double({ min: def.min - 0.2 * span, max: def.max + 0.2 * span, noNaN: true })
              .map(num),
          },
          { weight: 3, arbitrary: fc.constantFrom(def.min, def.max, -def.max, def.min / 2, 0).map(num) },
          // near the default (a user adjusting the VLCC), so that many entries are accepted and run
          {
            weight: 40,
            arbitrary: fc
              .double({ min: 0.6, max: 1.4, noNaN: true })
              .map((f) => num(def.defaultValue === 0 ? 100 * f : Math.min(def.max, def.defaultValue * f))),
          },
          { weight: 1, arbitrary: edgeNumber.map(num) },
          // small positive values, log-uniform (where T = T′·L/U meets the step, breadth meets 0.6 L)
          { weight: 5, arbitrary: fc.double({ min: -4, max: 1, noNaN: true }).map((u) => num(10 ** u)) },
          {
            weight: 2,
            arbitrary: fc.constantFrom<Entry>(
              ['', null],
              ['1,000', null],
              ['-1,000', null],
              ['12,500', null],
              ['15,5', 15.5],
              ['0,125', 0.125],
              ['abc', null],
              ['1e400', null],
              [' 5 ', 5],
              ['-0', -0],
              ['+3', 3],
              ['.5', 0.5],
              ['5.', 5],
              ['0x10', null],
              ['∞', null],
              ['NaN', null],
              ['Infinity', null],
              ['1 000', null],
            ),
          },
        );
      };
      const formArb = fc.record({
        entries: fc.record(
          Object.fromEntries(FIELD_DEFS.map((d) => [d.id, typed(d)])) as Record<FieldId, fc.Arbitrary<Entry>>,
        ),
        mmg: fc.boolean(),
        ghost: fc.boolean(),
        dtS: fc.constantFrom(0.05, 0.05, 0.01, 0.1, 0.5, 1),
        maxRudderDeg: fc.constantFrom(35, 35, 20, 45),
      });
      // The file's own names for the form's fields (ships[i].<path>), written out here.
      const FILE_PATH: Record<string, FieldId> = {
        'start.latDeg': 'latDeg',
        'start.lngDeg': 'lngDeg',
        'model.kPrime': 'kPrime',
        'model.tPrime': 'tPrime',
        lengthM: 'lengthM',
        breadthM: 'breadthM',
        speedKn: 'speedKn',
        'start.headingDeg': 'headingDeg',
        'rudder.rateDegPerS': 'rudderRateDegPerS',
        'rudderCommands[0].deg': 'rudderCommandDeg',
      };
      const fieldOfFileIssue = (issue: string): FieldId | null => {
        const m = /^ships\[[01]\]\.([\w.[\]]+): \S/.exec(issue);
        return m ? (FILE_PATH[m[1]] ?? null) : null;
      };
      const label = (id: FieldId) => FIELD_DEFS.find((d) => d.id === id)!.label;
      const tally = { accepted: 0, refusedAtField: 0, refusedByRules: 0, notANumber: 0 };
      fc.assert(
        fc.property(formArb, ({ entries, mmg, ghost, dtS, maxRudderDeg }) => {
          const e = { ...entries } as Record<FieldId, Entry>;
          // An MMG preset fixes L and B: the page writes the preset's into those fields.
          if (mmg) {
            e.lengthM = num(320);
            e.breadthM = num(58);
          }
          const texts = Object.fromEntries(FIELD_DEFS.map((d) => [d.id, e[d.id][0]])) as Record<
            FieldId,
            string
          >;
          const ctx: FormContext = {
            model: mmg ? { type: 'mmg', preset: 'KVLCC2' } : { type: 'nomoto' },
            ghost,
            dtS,
            maxRudderDeg,
          };
          const ktUsed = !mmg || ghost;
          const applies = (id: FieldId) => ktUsed || (id !== 'kPrime' && id !== 'tPrime');
          // The page's own check (src/ui/form/formCheck.ts, called by inputPanel.ts on every keystroke).
          const form = checkForm(texts, ctx);
          // Every refusal is at a field the form shows, named by its label.
          for (const p of form.problems) {
            expect(p.field, p.message).not.toBeNull();
            expect(applies(p.field!), `${p.field} does not apply here`).toBe(true);
            expect(p.message.startsWith(`${label(p.field!)}: `), p.message).toBe(true);
            expect(p.message, 'a file name leaked into the page').not.toMatch(
              /\b(dtS|tPrime|kPrime|lengthM|breadthM|speedKn|rateDegPerS)\b|\(got /,
            );
          }
          const unreadable = FIELD_DEFS.filter((d) => applies(d.id) && e[d.id][1] === null).map((d) => d.id);
          if (unreadable.length > 0) {
            // Not a number: refused at that very field, never read as some other number.
            expect(form.values).toBeNull();
            for (const id of unreadable)
              expect(
                form.problems.some((p) => p.field === id),
                `${id}: "${e[id][0]}"`,
              ).toBe(true);
            tally.notANumber++;
            return;
          }
          const v = (id: FieldId) =>
            applies(id) ? (e[id][1] as number) : FIELD_DEFS.find((d) => d.id === id)!.defaultValue;
          // The same ship written as a scenario file by hand, and loaded as the CLI loads files.
          const own = {
            name: 'Own ship',
            role: 'own',
            model: mmg
              ? { type: 'mmg', preset: 'KVLCC2' }
              : { type: 'nomoto', kPrime: v('kPrime'), tPrime: v('tPrime') },
            lengthM: v('lengthM'),
            breadthM: v('breadthM'),
            speedKn: v('speedKn'),
            rudder: { rateDegPerS: v('rudderRateDegPerS'), maxDeg: maxRudderDeg },
            start: { latDeg: v('latDeg'), lngDeg: v('lngDeg'), headingDeg: v('headingDeg') },
            rudderCommands: [{ atS: 0, deg: v('rudderCommandDeg') }],
          };
          const ghostShip = mmg
            ? {
                ...own,
                role: 'own',
                ghostOf: 0,
                name: 'Ghost',
                model: { type: 'nomoto', kPrime: v('kPrime'), tPrime: v('tPrime') },
              }
            : {
                ...own,
                role: 'own',
                ghostOf: 0,
                name: 'Ghost',
                model: { type: 'mmg', preset: 'KVLCC2' },
                lengthM: 320,
                breadthM: 58,
              };
          const file = JSON.stringify({
            version: 1,
            name: 'Interactive run',
            dtS,
            ships: ghost ? [own, ghostShip] : [own],
          });
          let fileScenario: Scenario | null = null;
          let fileFields: (FieldId | null)[] = [];
          try {
            fileScenario = loadScenario(file);
          } catch (err) {
            if (!(err instanceof ScenarioError)) throw err;
            fileFields = err.issues.map(fieldOfFileIssue);
          }
          // One set of rules: the form accepts exactly what the file loader accepts.
          expect(
            form.values !== null,
            `form ${form.values !== null ? 'accepted' : `refused (${form.problems.map((p) => p.message).join('; ')})`}, file ${fileScenario ? 'accepted' : 'refused'}: ${file}`,
          ).toBe(fileScenario !== null);
          if (fileScenario) {
            const strip = (s: Scenario) => s.ships.map(({ name: _n, ...rest }) => rest);
            // As a file would write them (a typed "-0" is 0 in JSON).
            expect(JSON.parse(JSON.stringify(strip(form.scenario!)))).toEqual(strip(fileScenario));
            runsFinite(form.scenario!);
            tally.accepted++;
            return;
          }
          // Refused: the form marks a field the file's problems name too (the loader stops before
          // its cross-field rules when a field is out of range, so the form may mark more).
          expect(form.problems.length).toBeGreaterThan(0);
          expect(
            form.problems.some((p) => fileFields.includes(p.field)),
            `form: ${form.problems.map((p) => p.field).join(', ')}; file: ${fileFields.join(', ')}`,
          ).toBe(true);
          const ruleOnly = FIELD_DEFS.every(
            (d) => validateField(defFor(d, maxRudderDeg), texts[d.id]).ok || !applies(d.id),
          );
          tally[ruleOnly ? 'refusedByRules' : 'refusedAtField']++;
        }),
        { numRuns: 10_000, seed: 13 },
      );
      console.log('form entries:', tally);
      expect(tally.accepted).toBeGreaterThan(1000);
      expect(tally.refusedAtField).toBeGreaterThan(500);
      expect(tally.refusedByRules).toBeGreaterThan(100);
      expect(tally.notANumber).toBeGreaterThan(100);
    },
  );
});
