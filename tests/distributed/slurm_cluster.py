"""A single-node Slurm cluster on this machine, for the distributed tests (issue 29).

Debian's slurmctld and slurmd (22.05) with munge, every file in a temporary folder: a fresh
munge key, a slurm.conf written here (proctrack/linuxproc and task/none, which need no cgroups
or systemd), ports of their own. Each daemon runs in the foreground as a child of this process
and is stopped by its process id (SIGTERM, then SIGKILL), so nothing outlives the test.

    with SlurmCluster() as c:
        job = c.sbatch(["--array=0-3", "job.sh"])
        c.wait(job)
"""
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time

SLURM_CONF = """ClusterName=spectradtest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={d_port}
AuthType=auth/munge
AuthInfo=socket={dir}/munge/sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation={dir}/state
SlurmdSpoolDir={dir}/spool
SlurmctldPidFile={dir}/slurmctld.pid
SlurmdPidFile={dir}/slurmd.pid
SlurmctldLogFile={dir}/slurmctld.log
SlurmdLogFile={dir}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
InactiveLimit=0
MinJobAge=600
KillWait=2
Waittime=0
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN
PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""

FINAL = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "PREEMPTED", "BOOT_FAIL",
         "DEADLINE"}


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class SlurmCluster:
    def __init__(self, cpus=2):
        self.cpus = cpus
        self.procs = []
        self.dir = None

    def __enter__(self):
        for tool in ("munged", "slurmctld", "slurmd", "sbatch", "scontrol"):
            if not shutil.which(tool):
                raise RuntimeError(f"{tool} is missing: `make deps` installs slurmctld, slurmd, slurm-client, munge")
        self.dir = tempfile.mkdtemp(prefix="spectrad-slurm-")
        d = self.dir
        os.chmod(d, 0o711)  # munged insists on execute permission along the socket's path
        for sub in ("munge", "state", "spool"):
            os.mkdir(os.path.join(d, sub))
        os.chmod(os.path.join(d, "munge"), 0o711)
        key = os.path.join(d, "munge", "key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        self.conf = os.path.join(d, "slurm.conf")
        with open(self.conf, "w") as f:
            # the short host name (Slurm's), addressed on the loopback: no DNS needed
            self.host = socket.gethostname().split(".")[0]
            f.write(SLURM_CONF.format(host=self.host, dir=d, cpus=self.cpus, ctld_port=free_port(),
                                      d_port=free_port()))
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        try:
            self._start(["munged", "-F", f"--key-file={key}", f"--socket={d}/munge/sock",
                         f"--log-file={d}/munge/log", f"--pid-file={d}/munge/pid", f"--seed-file={d}/munge/seed"],
                        "munged")
            self._wait_for(lambda: os.path.exists(f"{d}/munge/sock"), "munged's socket")
            self._start(["slurmctld", "-D", "-i"], "slurmctld")
            self._wait_for(lambda: self._ok(["scontrol", "ping"], "UP"), "slurmctld")
            self._start(["slurmd", "-D", "-N", self.host], "slurmd")
            self._wait_for(lambda: self._ok(["sinfo", "-h", "-o", "%T"], "idle"), "the node to be idle")
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def _start(self, cmd, name):
        log = open(os.path.join(self.dir, name + ".out"), "w")
        self.procs.append((name, subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=self.env)))

    def _ok(self, cmd, word):
        r = subprocess.run(cmd, capture_output=True, text=True, env=self.env)
        return r.returncode == 0 and word in r.stdout

    def _wait_for(self, ready, what, timeout=30):
        t0 = time.time()
        while time.time() - t0 < timeout:
            for name, p in self.procs:
                if p.poll() is not None:
                    raise RuntimeError(f"{name} exited ({p.returncode}): {self.log(name)}")
            if ready():
                return
            time.sleep(0.2)
        raise RuntimeError(f"timed out waiting for {what}: " + " | ".join(self.log(n) for n, _ in self.procs))

    def log(self, name):
        try:
            with open(os.path.join(self.dir, name + ".out")) as f:
                return f.read()[-2000:]
        except OSError:
            return ""

    def __exit__(self, *exc):
        for name, p in reversed(self.procs):  # by process id: slurmd, slurmctld, munged
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.procs = []
        if self.dir:
            shutil.rmtree(self.dir, ignore_errors=True)
        return False

    def run(self, cmd, **kw):
        return subprocess.run(cmd, capture_output=True, text=True, env=self.env, **kw)

    def sbatch(self, args, cwd):
        r = self.run(["sbatch", "--parsable"] + args, cwd=cwd)
        if r.returncode != 0:
            raise RuntimeError(f"sbatch {args}: {r.stderr}")
        return r.stdout.strip().split(";")[0]

    def states(self, job):
        """{task id or job id: state} of a job (an array's tasks each)."""
        r = self.run(["scontrol", "-o", "show", "job", job])
        out = {}
        for line in r.stdout.splitlines():
            f = dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
            out[f.get("ArrayTaskId", f.get("JobId"))] = f.get("JobState")
        return out

    def wait(self, job, timeout=300, until=None):
        """Waits until every task of `job` is in a final state (or `until(states)` holds)."""
        t0 = time.time()
        while time.time() - t0 < timeout:
            s = self.states(job)
            if s and (until(s) if until else all(v in FINAL for v in s.values())):
                return s
            time.sleep(0.3)
        raise RuntimeError(f"job {job} did not finish in {timeout} s: {self.states(job)}\n{self.log('slurmctld')}")
