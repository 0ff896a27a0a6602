"""Stand-ins the tests share (no ROS)."""


class HeldWorker:
    """A stand-in for ``Worker`` that runs a job (in this process) only when released."""

    def __init__(self):
        self.jobs, self.done, self.busy, self.order = {}, [], None, []

    def submit(self, key, target, *args):
        self.jobs[key] = args
        self.order.append(key)

    def prioritize(self, key):
        self.order.remove(key)
        self.order.insert(0, key)

    def release(self, key):
        from cpg_ros.cycles.cycle_supply import run_job
        job, cache_dir = self.jobs.pop(key)
        self.order.remove(key)
        try:
            self.done.append((key, True, run_job(job, cache_dir)))
        except Exception as exc:  # noqa: BLE001
            self.done.append((key, False, str(exc)))

    def results(self):
        out, self.done = self.done, []
        return out

    def close(self):
        pass


class Log:
    """A logger that keeps its lines: (severity, text)."""

    def __init__(self):
        self.lines = []

    def info(self, text):
        self.lines.append(('info', text))

    def warning(self, text):
        self.lines.append(('warning', text))

    def error(self, text):
        self.lines.append(('error', text))
