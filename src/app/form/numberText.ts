/**
 * How the page reads a number typed into any field — the ship form, Generate traffic, the trial
 * and Environment panels — so "1,000" means the same (nothing) everywhere. Pure.
 */

/** Digits grouped in threes by commas ("1,000", "-12,500,000"): a thousands separator, never a decimal comma. */
const THOUSANDS = /^[+-]?[1-9]\d{0,2}(,\d{3})+$/;

/**
 * Reads a number as typed on the page. A decimal comma is read as a point ("15,5" = 15.5), but a
 * comma that can only be a thousands separator ("1,000") is refused, never read as 1. `why` is a
 * sentence to put after the field's label.
 */
export function readNumber(text: string): { ok: true; value: number } | { ok: false; why: string } {
  const raw = text.trim();
  if (raw === '') return { ok: false, why: 'enter a number.' };
  if (THOUSANDS.test(raw))
    return {
      ok: false,
      why: `"${text}" looks like a number with a thousands separator: type it without the comma (${raw.replace(/,/g, '')}), or use a point for decimals.`,
    };
  const t = raw.replace(',', '.');
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t))
    return { ok: false, why: `"${text}" is not a number.` };
  const v = Number(t);
  if (!Number.isFinite(v)) return { ok: false, why: 'the number is too large.' };
  return { ok: true, value: v };
}
