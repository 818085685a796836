"""Progress: a tqdm bar in a notebook (or on a terminal) where tqdm is
installed; nothing otherwise -- stderr stays quiet when it is not a
terminal."""
import sys


def _in_notebook():
    try:
        from IPython import get_ipython
        ip = get_ipython()
        return ip is not None and "IPKernelApp" in ip.config
    except Exception:
        return False


def want(progress):
    """progress: None (auto: a notebook, or stderr a terminal), True, False
    or a callable(frac, what)."""
    if callable(progress) or isinstance(progress, bool):
        return progress
    return _in_notebook() or sys.stderr.isatty()


class Bar:
    """A bar over total units (cases, or 1000ths of a run) or a callable."""

    def __init__(self, progress, total, desc):
        self.fn = progress if callable(progress) else None
        self.bar = None
        self.total = total
        self.n = 0
        if progress is True or (progress and not self.fn):
            try:
                from tqdm.auto import tqdm
                self.bar = tqdm(total=total, desc=desc, leave=False)
            except ImportError:
                self.bar = None

    def to(self, n, what=""):
        n = min(max(int(n), 0), self.total)
        if self.fn:
            self.fn(n / self.total if self.total else 1.0, what)
        if self.bar is not None and n > self.n:
            self.bar.update(n - self.n)
            if what:
                self.bar.set_description(what, refresh=False)
        self.n = max(self.n, n)

    def close(self):
        if self.bar is not None:
            self.bar.close()
