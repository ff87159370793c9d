"""meso: surface mesostructure maps for pipeline scripts.

Images are NumPy float32 arrays shaped (height, width, channels). Every call releases the GIL
while it works, so threads (and Dask workers) run meso calls in parallel. Errors are
meso.Error subclasses (UsageError, InputError, OutputError, MissingFeatureError,
FailureError) whose str() is meso's one-line error message.
"""
from . import _meso
from ._meso import *  # noqa: F401,F403
from ._meso import __version__  # noqa: F401


def run_job(job, base_dir="."):
    # A Python function pickles by name, which a compiled one cannot: Dask and multiprocessing
    # ship meso.run_job to their workers as it is.
    return _meso.run_job(job, base_dir)


run_job.__doc__ = _meso.run_job.__doc__


def bake(job=None, base_dir=".", **options):
    """Bakes in memory; options as dict `job` and/or keyword arguments (max_front for
    --max-front). Returns {map name: float32 array}. See meso._meso.bake."""
    merged = dict(job or {})
    merged.update({key.replace("_", "-"): value for key, value in options.items()})
    return _meso.bake(merged, base_dir)
