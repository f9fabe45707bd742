/**
 * The study file's schema (DESIGN.md "Study"), version 1. Field names are a contract with users'
 * files: keep them exactly. A variant's `traffic` overrides fields of the scenario's `traffic` and
 * its `environment` replaces the scenario's; both are checked afterwards with the scenario's own
 * rules (studyFile.ts), so they are only objects here.
 *
 *   { "version": 1, "name": "…", "scenario": "strait.json" | { …an inline scenario with traffic… },
 *     "runs": 100, "firstSeed": 1, "durationS": 21600,
 *     "variants": [{ "name": "today" }, { "name": "+30 %", "traffic": { "count": 390 }, "environment": {…} }],
 *     "nearMissM": [926, 1852], "gridM": 1000 }
 */
import '../zodSetup';
import { z } from 'zod';
import { MAX_DURATION_S } from '../scenarioLimits';

/** Bounds that keep a study's outputs a size a person can open (runs × variants run files). */
export const MAX_STUDY_RUNS = 10_000;
export const MAX_STUDY_VARIANTS = 20;
export const MAX_NEAR_MISS_THRESHOLDS = 8;
export const MAX_NEAR_MISS_M = 100_000;
export const MIN_GRID_M = 10;
export const MAX_GRID_M = 1_000_000;
const MAX_NAME = 200;

const finite = (what = 'must be a finite number') => z.number({ error: what }).refine(Number.isFinite, what);
const text = (what: string) =>
  z.string({ error: `must be text (${what})` }).max(MAX_NAME, `must be at most ${MAX_NAME} characters`);
const object = (what: string) =>
  z.record(z.string(), z.unknown(), { error: `must be an object {…} (${what})` });

export const variantSchema = z
  .object({
    name: text("the variant's name").min(1, 'must not be empty'),
    traffic: object('traffic fields to override').optional(),
    environment: object("the environment, replacing the scenario's").optional(),
  })
  .strict();

export const studySchema = z
  .object({
    version: z.literal(1, 'must be 1 (the only study version this simulator reads)'),
    name: text("the study's name"),
    scenario: z.union(
      [text('a path relative to the study file').min(1, 'must not be empty'), object('a scenario')],
      {
        error: 'must be a path relative to the study file or an inline scenario {…}',
      },
    ),
    runs: z
      .int('must be a whole number')
      .gte(1, 'must be ≥ 1')
      .lte(MAX_STUDY_RUNS, `must be ≤ ${MAX_STUDY_RUNS}`),
    firstSeed: z
      .int('must be a whole number')
      .gte(-Number.MAX_SAFE_INTEGER, 'must be a safe integer')
      .lte(Number.MAX_SAFE_INTEGER - MAX_STUDY_RUNS, `must be ≤ ${Number.MAX_SAFE_INTEGER - MAX_STUDY_RUNS}`),
    durationS: finite().gt(0, 'must be > 0').lte(MAX_DURATION_S, `must be ≤ ${MAX_DURATION_S} s`),
    variants: z
      .array(variantSchema, { error: 'must be a list of variants […]' })
      .min(1, 'must list at least one variant')
      .max(MAX_STUDY_VARIANTS, `must list at most ${MAX_STUDY_VARIANTS} variants`)
      .superRefine((vs, ctx) => {
        const seen = new Set<string>();
        vs.forEach((v, i) => {
          if (seen.has(v.name))
            ctx.addIssue({
              code: 'custom',
              message: 'must differ from every other variant',
              path: [i, 'name'],
              input: v.name,
            });
          seen.add(v.name);
        });
      }),
    nearMissM: z
      .array(finite().gt(0, 'must be > 0').lte(MAX_NEAR_MISS_M, `must be ≤ ${MAX_NEAR_MISS_M} m`), {
        error: 'must be a list of distances in metres […]',
      })
      .min(1, 'must list at least one distance')
      .max(MAX_NEAR_MISS_THRESHOLDS, `must list at most ${MAX_NEAR_MISS_THRESHOLDS} distances`)
      .refine((ds) => new Set(ds).size === ds.length, 'must not list a distance twice'),
    gridM: finite().gte(MIN_GRID_M, `must be ≥ ${MIN_GRID_M} m`).lte(MAX_GRID_M, `must be ≤ ${MAX_GRID_M} m`),
  })
  .strict();

export type StudyFile = z.output<typeof studySchema>;
export type StudyVariant = StudyFile['variants'][number];
