"""A CUDA MPS control daemon for several LAMMPS processes on one GPU.

Without MPS, processes that share a GPU take turns on it (time slices): the GPU main job's two
N = 32768 cases, run at once, each took about 10 times as long per step as one alone. Under an
MPS daemon their kernels run side by side: four N = 32768 rod gases at once each took
1.10-1.14 times the loop time of one alone (one H100, 2026-12-25, doc/howto_hcs.rst section 6).

daemon() starts nvidia-cuda-mps-control in a pipe directory of its own, exports that
directory (CUDA_MPS_PIPE_DIRECTORY) to the processes started inside the block, and stops the
daemon when the block ends, also on an error. Inside a block of a daemon that is already running
(the caller's CUDA_MPS_PIPE_DIRECTORY holds its control pipe) it starts none; with
enabled=False it does nothing (the callers' --mps switch)."""
import contextlib
import os
import shutil
import subprocess
import tempfile

CONTROL = "nvidia-cuda-mps-control"
ENV = ("CUDA_MPS_PIPE_DIRECTORY", "CUDA_MPS_LOG_DIRECTORY")


def running():
    """The caller's MPS pipe directory if a daemon listens there, else None."""
    d = os.environ.get(ENV[0])
    return d if d and os.path.exists(os.path.join(d, "control")) else None


@contextlib.contextmanager
def daemon(control=CONTROL, enabled=True):
    already = running()
    if already or not enabled:
        yield already
        return
    exe = shutil.which(control)
    if exe is None:
        raise RuntimeError(f"{control} not found: MPS comes with the NVIDIA driver "
                           "(run the cases one at a time without it: --jobs 1)")
    pipe = tempfile.mkdtemp(prefix="spherocyl-mps-")
    env = dict(zip(ENV, (pipe, os.path.join(pipe, "log"))))
    os.makedirs(env[ENV[1]])
    saved = {k: os.environ.get(k) for k in ENV}
    r = subprocess.run([exe, "-d"], env=dict(os.environ, **env), capture_output=True, text=True)
    if r.returncode != 0:
        shutil.rmtree(pipe, ignore_errors=True)
        raise RuntimeError(f"{control} -d failed ({r.returncode}): {r.stderr.strip()}")
    os.environ.update(env)
    try:
        yield pipe
    finally:
        subprocess.run([exe], input="quit\n", text=True, env=dict(os.environ, **env),
                       capture_output=True)
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
        shutil.rmtree(pipe, ignore_errors=True)
