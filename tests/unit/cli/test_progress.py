"""Progress lines: none for quick runs, then at most one per interval, on stderr only."""

from chuteflow.cli.progress import Progress


def test_quick_runs_print_nothing_and_long_ones_are_throttled(capsys, monkeypatch):
    clock = iter([0.0, 0.5, 2.5, 2.5, 2.9, 4.0, 4.0])
    monkeypatch.setattr("chuteflow.cli.progress.time.perf_counter", lambda: next(clock))
    reporter = Progress("chuteflow full", delay=2.0, every=1.0)  # created at t = 0
    reporter.report("early")  # t = 0.5: before the delay
    reporter.report("first")  # t = 2.5 (checked and printed at 2.5)
    reporter.report("too soon")  # t = 2.9: within a second of the last line
    reporter.report("second")  # t = 4.0
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err == "chuteflow full:   2.5 s, first\nchuteflow full:   4.0 s, second\n"
