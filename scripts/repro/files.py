"""Files and the clock: atomic writes, YAML / JSON loads, the git commit, timestamps."""

import datetime
import json
import os
import shutil
import subprocess

import yaml

try:
    YamlLoader = yaml.CSafeLoader
except AttributeError:  # PyYAML without libyaml
    YamlLoader = yaml.SafeLoader

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def now_text():
    return datetime.datetime.now().strftime("%H:%M:%S")


def utc_now():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def say(text):
    print("[%s] %s" % (now_text(), text), flush=True)


def load_yaml(path):
    """The file's YAML, or None where it is missing or unreadable."""
    try:
        with open(path) as f:
            return yaml.load(f, Loader=YamlLoader)
    except (OSError, yaml.YAMLError):
        return None


def load_json(path):
    """The file's JSON, or None where it is missing or unreadable."""
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def write_atomically(path, text):
    # Through a temporary file, so a kill never leaves half a file under the real name.
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def copy_atomically(src, dst):
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    tmp = dst + ".tmp"
    shutil.copyfile(src, tmp)
    os.replace(tmp, dst)


def count_lines(path):
    """Lines of the file; 0 where it is missing."""
    try:
        with open(path, "rb") as f:
            return sum(1 for _ in f)
    except OSError:
        return 0


def log_tail(path, lines=25):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError:
        return "(no log)\n"


def git_commit():
    """The repository's short HEAD, with -dirty where the code (not the results) changed."""
    try:
        head = subprocess.run(["git", "-C", REPO, "rev-parse", "--short=12", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        # Changes to the code, not to results/ or data/ (which the runner itself writes).
        dirty = subprocess.run(["git", "-C", REPO, "diff", "--quiet", "HEAD", "--", ":/src",
                                ":/scripts"], capture_output=True).returncode != 0
        return head + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
