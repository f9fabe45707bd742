/**
 * The page's two message lines: the notice (information, 8 s) and the error banner (a refusal or a
 * failure: it stays until dismissed, replaced by another, or cleared by Start). A progress line
 * ('progress') stays in the notice while its work goes on and is ended by that work — with its
 * result, or with `notify('', 'progress')` when the result is said elsewhere (a refusal in the
 * banner). Every flow says what happened through `notify`, so a message is never lost in a console.
 */
export type Notify = (message: string, kind?: 'info' | 'error' | 'progress') => void;

export interface Notices {
  readonly notify: Notify;
  /** Clears the error banner (Start clears an earlier refusal). */
  clearError(): void;
  /** Clears the error banner only if it still shows a message starting with `prefix`. */
  clearErrorStartingWith(prefix: string): void;
  /** The banner element, for a bar that sits after it (Undo). */
  readonly errorBanner: HTMLElement;
}

const INFO_MS = 8000;

export function mountNotices(notice: HTMLElement, errorBanner: HTMLElement): Notices {
  let noticeTimer = 0;
  /** The notice shows a progress line (ended by its work, not by a timer). */
  let inProgress = false;
  const dismiss = document.createElement('button');
  dismiss.type = 'button';
  dismiss.className = 'dismiss';
  // no text of its own: the banner's text is the message alone (the × is drawn by CSS)
  dismiss.setAttribute('aria-label', 'Dismiss');
  dismiss.title = 'Dismiss';
  dismiss.addEventListener('click', () => clearError());
  function clearError(): void {
    errorBanner.replaceChildren();
  }
  const notify: Notify = (message, kind = 'info') => {
    if (kind === 'error') {
      errorBanner.replaceChildren(message, dismiss);
      if (!message) clearError();
      return;
    }
    window.clearTimeout(noticeTimer);
    if (kind === 'progress' && !message) {
      // the work ended (its result said elsewhere): its progress line goes
      if (inProgress) notice.textContent = '';
      inProgress = false;
      return;
    }
    notice.textContent = message;
    inProgress = kind === 'progress';
    if (!inProgress) noticeTimer = window.setTimeout(() => (notice.textContent = ''), INFO_MS);
  };
  return {
    notify,
    errorBanner,
    clearError,
    clearErrorStartingWith: (prefix) => {
      if (errorBanner.textContent?.startsWith(prefix)) clearError();
    },
  };
}
