"""The names of a pipeline directory (the pipeline's run_layout.h writes them) and of an
evaluation directory (eval.launch's), in one place for the scripts."""

import re

PIPELINE_FILE = "pipeline.yaml"  # the pipeline's summary
PHASE_FILE = "phase.yaml"        # a training phase's marker, written when it finished
RELABEL_FILE = "relabel.yaml"    # a relabel round's summary
REPORT_DIR = "report"            # the retrieval report of every trained phase
RESULTS_FILE = "results.json"    # an evaluation's results
TEACHER = "teacher"

_STUDENT = re.compile(r"^student_([1-9][0-9]*)$")
_RELABEL = re.compile(r"^relabel_round_([1-9][0-9]*)$")


def student(r):
    return "student_%d" % r


def relabel_round(r):
    return "relabel_round_%d" % r


def trainer_round(name):
    """teacher -> 0, student_<r> -> r, anything else -> None."""
    if name == TEACHER:
        return 0
    m = _STUDENT.match(name)
    return int(m.group(1)) if m else None


def relabel_round_of(name):
    """relabel_round_<r> -> r, anything else -> None."""
    m = _RELABEL.match(name)
    return int(m.group(1)) if m else None


def is_trainer(name):
    return trainer_round(name) is not None


def is_student(name):
    return bool(trainer_round(name))
