"""Runs a command against faults it cannot cause itself: a full file system, a file-size limit,
a signal at a chosen moment; and tells whether the files it should have left alone are intact.

A full disk is a tmpfs of a few pages mounted in a private mount namespace (`unshare -m`, as
root), so nothing outside the command sees it. Where that is not allowed, the fallback is
RLIMIT_FSIZE, under which a write past the limit fails with EFBIG as it would with ENOSPC.
"""
from __future__ import annotations

import contextlib
import hashlib
import os
import resource
import shlex
import signal
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
import time
from typing import Callable, Iterator, Sequence

PYTHON = "/usr/bin/python3"


@dataclass(frozen=True)
class Outcome:
    status: int
    stdout: str
    stderr: str

    @property
    def message_lines(self) -> list[str]:
        return [line for line in self.stderr.splitlines() if line.strip()]


def _can_mount() -> bool:
    if os.geteuid() != 0:
        return False
    probe = subprocess.run(["unshare", "-m", "--propagation", "private", "true"],
                           capture_output=True)
    return probe.returncode == 0


CAN_MOUNT = _can_mount()


def listing(folder: Path) -> dict[str, str]:
    """Every regular file directly in `folder`, by name, with its SHA-256."""
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.iterdir()) if p.is_file()}


def run_on_full_disk(command: Sequence[str], folder: Path, free_bytes: int = 0,
                     cwd: Path | None = None, env: dict[str, str] | None = None,
                     timeout: float = 300) -> tuple[Outcome, dict[str, str]]:
    """Runs `command` with `folder` replaced, for it alone, by a tiny file system that holds
    copies of the folder's files and then about `free_bytes` of room; returns its outcome and
    the folder's files as the command left them (`listing`). The real folder is not touched.

    Without mount namespaces every file the command writes is limited to `free_bytes` by
    RLIMIT_FSIZE instead, on the real folder.
    """
    if not CAN_MOUNT:
        outcome = run_with_file_limit(command, free_bytes, cwd=cwd, env=env, timeout=timeout)
        return outcome, listing(folder)
    used = sum(p.stat().st_size for p in folder.iterdir() if p.is_file())
    disk = shlex.quote(str(folder))
    script = f"""
set -e
stash=$(mktemp -d)
cp -a {disk}/. "$stash"/
mount -t tmpfs -o size={used + free_bytes + 64 * 4096} bvhlab-faults {disk}
cp -a "$stash"/. {disk}/
rm -rf "$stash"
dd if=/dev/zero of={disk}/.filler bs=4096 2>/dev/null || true
truncate -s -{free_bytes} {disk}/.filler
set +e
{shlex.join(command)} 2>"$BVHLAB_FAULTS_ERR" >"$BVHLAB_FAULTS_OUT"
status=$?
rm -f {disk}/.filler
cd {disk} && for f in * .[!.]*; do [ -f "$f" ] && sha256sum -- "$f"; done
exit $status
"""
    outcome, script_out = _in_namespace(script, cwd, env, timeout)
    files = {}
    for line in script_out.splitlines():
        digest, name = line.split(maxsplit=1)
        files[name] = digest
    return outcome, files


def _in_namespace(script: str, cwd: Path | None, env: dict[str, str] | None,
                  timeout: float) -> tuple[Outcome, str]:
    """Runs a bash script in a private mount namespace; the command it runs writes its output to
    $BVHLAB_FAULTS_OUT and $BVHLAB_FAULTS_ERR, the script's own stdout is returned beside it."""
    with _capture() as (out_path, err_path):
        run_env = dict(env if env is not None else os.environ)
        run_env.update(BVHLAB_FAULTS_OUT=str(out_path), BVHLAB_FAULTS_ERR=str(err_path))
        done = subprocess.run(["unshare", "-m", "--propagation", "private", "bash", "-c", script],
                              capture_output=True, text=True, cwd=cwd, env=run_env,
                              timeout=timeout)
        outcome = Outcome(done.returncode, out_path.read_text(errors="replace"),
                          err_path.read_text(errors="replace") + done.stderr)
    return outcome, done.stdout


@contextlib.contextmanager
def _capture() -> Iterator[tuple[Path, Path]]:
    with tempfile.TemporaryDirectory(prefix="bvhlab-faults-") as tmp:
        yield Path(tmp) / "stdout", Path(tmp) / "stderr"


def run_with_file_limit(command: Sequence[str], max_file_bytes: int, cwd: Path | None = None,
                        env: dict[str, str] | None = None, timeout: float = 300) -> Outcome:
    """Runs `command` unable to make any file larger than `max_file_bytes` (EFBIG, as a full
    disk's ENOSPC; SIGXFSZ ignored so that the write fails instead of killing the process)."""
    def limit() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (max_file_bytes, max_file_bytes))

    done = subprocess.run(list(command), capture_output=True, text=True, cwd=cwd, env=env,
                          timeout=timeout, preexec_fn=limit)
    return Outcome(done.returncode, done.stdout, done.stderr)


def run_and_signal(command: Sequence[str], signum: int, when: str, cwd: Path | None = None,
                   env: dict[str, str] | None = None, timeout: float = 300) -> Outcome:
    """Starts `command`, waits until a line containing `when` appears on its stderr, sends it
    `signum` and waits for it to end. The process is its own group's leader, so a test can see
    whether children it started outlive it (`orphans`)."""
    proc = subprocess.Popen(list(command), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, cwd=cwd, env=env, start_new_session=True)
    assert proc.stderr is not None and proc.stdout is not None
    seen: list[str] = []
    for line in proc.stderr:
        seen.append(line)
        if when in line:
            proc.send_signal(signum)
            break
    try:
        rest_out, rest_err = proc.communicate(timeout=timeout)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    return Outcome(proc.returncode, rest_out, "".join(seen) + rest_err)


def orphans(process_group: int) -> list[int]:
    """Processes still alive in a process group (those a killed parent left behind)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                if os.getpgid(int(entry.name)) == process_group:
                    found.append(int(entry.name))
            except ProcessLookupError:
                continue
    return found


def _default_interrupts() -> None:
    """A background job of a shell, or nohup, starts the tests with SIGINT or SIGHUP ignored,
    which a command would inherit: it gets their default action, as a terminal's job would."""
    for s in (signal.SIGINT, signal.SIGHUP):
        signal.signal(s, signal.SIG_DFL)


def run_and_signal_when(command: Sequence[str], signum: int, ready: Callable[[], bool],
                        cwd: Path | None = None, env: dict[str, str] | None = None,
                        timeout: float = 300) -> Outcome:
    """Starts `command`, polls `ready()` (say, a file it writes exists) until it holds, sends it
    `signum` and waits for it to end. Raises AssertionError if the command ends first, so that a
    test whose moment never came fails instead of passing unsignalled."""
    proc = subprocess.Popen(list(command), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, cwd=cwd, env=env, start_new_session=True,
                            preexec_fn=_default_interrupts)
    try:
        deadline = time.monotonic() + timeout
        while not ready():
            if proc.poll() is not None or time.monotonic() > deadline:
                out, err = proc.communicate()
                raise AssertionError(f"{command[0]} ended (status {proc.returncode}) before the "
                                     f"moment to signal it: {err.strip()}")
            time.sleep(0.001)
        proc.send_signal(signum)
        out, err = proc.communicate(timeout=timeout)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    return Outcome(proc.returncode, out, err)


def run_with_cpu_limit(command: Sequence[str], cpu_seconds: int, cwd: Path | None = None,
                       env: dict[str, str] | None = None, timeout: float = 300) -> Outcome:
    """Runs `command` killed (SIGXCPU, then SIGKILL) once it has used `cpu_seconds` of CPU: a
    test that a command refuses its input before any work fails, instead of waiting, when the
    command does the work first."""
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_seconds, cpu_seconds + 1))

    done = subprocess.run(list(command), capture_output=True, text=True, cwd=cwd, env=env,
                          timeout=timeout, preexec_fn=limit)
    return Outcome(done.returncode, done.stdout, done.stderr)


def run_on_read_only(command: Sequence[str], folder: Path, cwd: Path | None = None,
                     env: dict[str, str] | None = None, timeout: float = 300) -> Outcome:
    """Runs `command` with `folder` read-only for it alone: a read-only bind mount in a private
    mount namespace (as root), else the folder's write permission taken away meanwhile (which
    binds only a user other than root)."""
    if not CAN_MOUNT:
        mode = folder.stat().st_mode
        folder.chmod(mode & ~0o222)
        try:
            done = subprocess.run(list(command), capture_output=True, text=True, cwd=cwd,
                                  env=env, timeout=timeout)
        finally:
            folder.chmod(mode)
        return Outcome(done.returncode, done.stdout, done.stderr)
    disk = shlex.quote(str(folder))
    script = f"""
set -e
mount --bind {disk} {disk}
mount -o remount,bind,ro {disk}
set +e
{shlex.join(command)} 2>"$BVHLAB_FAULTS_ERR" >"$BVHLAB_FAULTS_OUT"
"""
    return _in_namespace(script, cwd, env, timeout)[0]
