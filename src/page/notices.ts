/**
 * The page's two message lines: the notice (information, 8 s) and the error banner (12 s). Every
 * flow says what happened through `notify`, so a message is never lost in a console.
 */
export type Notify = (message: string, kind?: 'info' | 'error') => void;

export interface Notices {
  readonly notify: Notify;
  /** Clears the error banner (Start clears an earlier refusal). */
  clearError(): void;
  /** Clears the error banner only if it still shows a message starting with `prefix`. */
  clearErrorStartingWith(prefix: string): void;
  /** The banner element, for a bar that sits after it (Undo). */
  readonly errorBanner: HTMLElement;
}

export function mountNotices(notice: HTMLElement, errorBanner: HTMLElement): Notices {
  let timer = 0;
  const notify: Notify = (message, kind = 'info') => {
    const el = kind === 'error' ? errorBanner : notice;
    el.textContent = message;
    window.clearTimeout(timer);
    timer = window.setTimeout(() => (el.textContent = ''), kind === 'error' ? 12000 : 8000);
  };
  return {
    notify,
    errorBanner,
    clearError: () => (errorBanner.textContent = ''),
    clearErrorStartingWith: (prefix) => {
      if (errorBanner.textContent?.startsWith(prefix)) errorBanner.textContent = '';
    },
  };
}
