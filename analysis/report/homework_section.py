"""Section 2 of the report: the homework's table beside ours, and whole-process times."""
from __future__ import annotations

from analysis.figures import homework_loglog as fig_homework_loglog
from analysis.figures import homework_normalised as fig_homework_normalised
from analysis.load import homework
from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.tables import homework as table_homework
from analysis.tables import process_times as table_process_times

NOT_RUN = "Not run: {file} is absent."


def homework_section(inp: Inputs) -> Part:
    part = Part(["## 2. The homework's table reproduced", ""])
    df = inp.ours.frame("homework_table")
    if df is None:
        part.add(NOT_RUN.format(file=inp.file_of("homework_table")), "")
        return part
    machines = {inp.machine: df}
    o2 = inp.ours.frame("homework_table_o2")
    if o2 is not None:  # the same code at the homework's flags, beside ours
        machines[f"{inp.machine} at -O2"] = o2
    machines.update({h: r.frame("homework_table") for h, r in inp.others.items()
                     if r.frame("homework_table") is not None})
    t = table_homework.table(machines)
    process = None
    if inp.process is not None:
        process = table_process_times.table(inp.process.frame, df)
    others = " and on " + ", ".join(f"`{h}`" for h in inp.others if h in machines) \
        if set(inp.others) & set(machines) else ""
    part.add(f"The homework's times ({homework.MACHINE}: {homework.MACHINE_DESCRIPTION}; "
             f"{homework.TIMING}) beside ours on `{inp.machine}`{others}"
             + (" (*at -O2*: the same code built with the homework's -O2 and no -march=native, "
                "homework_table_o2)" if o2 is not None else "") + ". Ours: preprocessing is "
             "the cold build, ray tracing one image, medians [95% CI] of the repetitions; the "
             "total adds the two medians. N the homework could not run shows as *not run*.", "",
             part.table(table_homework.NAME, table_homework.markdown(t)), "")
    link = part.figure(fig_homework_loglog.NAME, fig_homework_loglog.figure(t, process, inp.machine))
    part.add(f"![Build and trace time against N, log-log]({link})", "")
    link = part.figure(fig_homework_normalised.NAME, fig_homework_normalised.figure(t))
    part.add(f"![Each machine normalised to its own N = 1]({link})", "",
             f"Normalised to each machine's own N = 1 row. {homework.MACHINE}'s preprocessing at "
             "N = 1 and 10 is 0.001 s, the resolution of `time`, so its normalised preprocessing "
             "curve starts from a floor.", "",
             "### Whole-process times", "")
    if process is None:
        part.add(NOT_RUN.format(file=inp.file_of("process_times")))
    else:
        part.add("The homework's times are whole processes under the UNIX `time` command. Ours "
                 "measured that way: the render tool under `/usr/bin/time` (wall, user, sys, peak "
                 "memory), the tool's own build and trace times, and the in-process Google "
                 "Benchmark medians (cold build + trace) for the same N. The difference is "
                 "process start, scene generation, image output and first-touch costs.", "",
                 part.table(table_process_times.NAME, table_process_times.markdown(process)))
    part.add("")
    return part
