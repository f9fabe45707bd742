/**
 * Opening a share link (io/shareLink.ts): the `#scenario=…` fragment is unpacked and its JSON goes to
 * the page's file loader (the same checks as a file, which refuses before anything changes).
 * A link that does not unpack gets a message saying what is on screen instead (the default page, a
 * restored run, the page as it was). Either way the fragment is then taken off the address, so a
 * reload restores the session instead of loading the link again. A link pasted into a tab already
 * on the page (a change of hash) is opened the same way.
 */
import { ShareLinkError, decodeShare, shareValueOf } from '../../io/shareLink';

export interface SharedScenarioOptions {
  /** Hands the unpacked JSON to the file loader. */
  load(json: string): void;
  notify(message: string, kind?: 'info' | 'error'): void;
  /** Removes the fragment from the address bar (history.replaceState). */
  clearFragment(): void;
  /** What is on screen when the link is refused ("The default page is shown"). */
  shown(): string;
}

/** Opens the link in `hash`; resolves true when there was one (loaded or refused). */
export async function openSharedScenario(hash: string, o: SharedScenarioOptions): Promise<boolean> {
  const value = shareValueOf(hash);
  if (value === null) return false;
  o.clearFragment();
  try {
    o.load(await decodeShare(value));
  } catch (e) {
    const why = e instanceof ShareLinkError ? e.message : `it could not be read (${(e as Error).message})`;
    o.notify(`This share link could not be opened: ${why}. ${o.shown()}; nothing was loaded.`, 'error');
  }
  return true;
}
