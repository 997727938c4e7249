#!/usr/bin/env python3
"""check_fusesoc_core.py -- static check of a FuseSoC CAPI2 core file (FuseSoC is not needed).

    python3 rtl/check_fusesoc_core.py [CORE_FILE]     (default: decas.core beside this script)

Checks:
  * the first line is exactly "CAPI=2:" and the file parses as YAML (a mapping);
  * "name" is a VLNV of the form [vendor]:library:name:version;
  * every fileset has a "files" list; every file named exists (relative to the .core file);
    a .vh file carries "is_include_file: true";
  * every *.v and *.vh file in the .core file's own directory (rtl/) is listed in some fileset;
  * every target names existing filesets and defined parameters; a target with a default_tool
    has a toplevel; a target's toplevel module is defined in one of its Verilog files, and
    every parameter the target exposes as vlogparam is a parameter of that module.
Exit status 0 when all checks pass, 1 with one line per problem otherwise, 2 on usage errors.
"""
import glob
import os
import re
import sys

try:
    import yaml
except ImportError:
    sys.stderr.write("check_fusesoc_core: python3-yaml (module yaml) is not installed\n")
    sys.exit(2)


def file_entries(fileset):
    """(name, attributes) for each entry of a fileset's files list."""
    for entry in fileset.get("files") or []:
        if isinstance(entry, str):
            yield entry, {}
        elif isinstance(entry, dict) and len(entry) == 1:
            name, attrs = next(iter(entry.items()))
            yield str(name), attrs if isinstance(attrs, dict) else {}
        else:
            yield None, entry


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    if len(argv) > 2:
        sys.stderr.write(__doc__)
        return 2
    core_path = os.path.abspath(argv[1] if len(argv) == 2 else os.path.join(here, "decas.core"))
    core_dir = os.path.dirname(core_path)
    shown = os.path.relpath(core_path)
    if shown.startswith(".."):
        shown = core_path
    problems = []

    try:
        with open(core_path) as f:
            text = f.read()
    except OSError as e:
        print("check_fusesoc_core: cannot read %s: %s" % (core_path, e))
        return 1
    first = text.splitlines()[0] if text else ""
    if first.rstrip() != "CAPI=2:":
        problems.append("first line must be 'CAPI=2:', found %r" % first)
    try:
        core = yaml.safe_load(text)
    except yaml.YAMLError as e:
        print("check_fusesoc_core: %s: not valid YAML: %s" % (core_path, e))
        return 1
    if not isinstance(core, dict):
        print("check_fusesoc_core: %s: top level is not a mapping" % core_path)
        return 1

    name = core.get("name")
    if not isinstance(name, str) or not re.fullmatch(r"[\w.-]*:[\w.-]*:[\w.-]+:[\w.-]+", name):
        problems.append("name must be a VLNV like ::decas:0.1.0, found %r" % (name,))

    filesets = core.get("filesets")
    if not isinstance(filesets, dict) or not filesets:
        problems.append("no filesets")
        filesets = {}
    listed = {}  # absolute path -> fileset
    for fs_name, fs in filesets.items():
        if not isinstance(fs, dict) or not isinstance(fs.get("files"), list):
            problems.append("fileset %s: no files list" % fs_name)
            continue
        for fname, attrs in file_entries(fs):
            if fname is None:
                problems.append("fileset %s: malformed entry %r" % (fs_name, attrs))
                continue
            path = os.path.normpath(os.path.join(core_dir, fname))
            if not os.path.isfile(path):
                problems.append("fileset %s: file %s does not exist (looked for %s)" % (fs_name, fname, path))
            if path in listed:
                problems.append("file %s listed twice (filesets %s and %s)" % (fname, listed[path], fs_name))
            listed[path] = fs_name
            if fname.endswith(".vh") and attrs.get("is_include_file") is not True:
                problems.append("fileset %s: %s must have is_include_file: true" % (fs_name, fname))

    for path in sorted(glob.glob(os.path.join(core_dir, "*.v")) + glob.glob(os.path.join(core_dir, "*.vh"))):
        if os.path.normpath(path) not in listed:
            problems.append("%s is not listed in any fileset of %s"
                            % (os.path.relpath(path, core_dir), os.path.basename(core_path)))

    params = core.get("parameters") or {}
    if not isinstance(params, dict):
        problems.append("parameters is not a mapping")
        params = {}
    for p_name, p in params.items():
        if not isinstance(p, dict) or "datatype" not in p or "paramtype" not in p:
            problems.append("parameter %s needs datatype and paramtype" % p_name)

    targets = core.get("targets")
    if not isinstance(targets, dict) or not targets:
        problems.append("no targets")
        targets = {}
    for t_name, t in targets.items():
        if not isinstance(t, dict):
            problems.append("target %s is not a mapping" % t_name)
            continue
        t_filesets = t.get("filesets") or []
        for fs_name in t_filesets:
            if fs_name not in filesets:
                problems.append("target %s: fileset %s is not defined" % (t_name, fs_name))
        t_params = [str(p).split("=", 1)[0] for p in (t.get("parameters") or [])]
        for p_name in t_params:
            if p_name not in params:
                problems.append("target %s: parameter %s is not defined" % (t_name, p_name))
        top = t.get("toplevel")
        if not top:
            if "default_tool" in t:
                problems.append("target %s: default_tool without toplevel" % t_name)
            continue
        # The toplevel module must be in one of the target's Verilog files, and its vlogparams
        # must be parameters of that module.
        module_text = None
        for fs_name in t_filesets:
            for fname, _ in file_entries(filesets.get(fs_name) or {}):
                if not fname or not fname.endswith(".v"):
                    continue
                path = os.path.normpath(os.path.join(core_dir, fname))
                if not os.path.isfile(path):
                    continue
                with open(path) as f:
                    src = f.read()
                m = re.search(r"\bmodule\s+%s\b(.*?)\bendmodule\b" % re.escape(top), src, re.S)
                if m:
                    module_text = m.group(1)
        if module_text is None:
            problems.append("target %s: toplevel module %s is not defined in its filesets" % (t_name, top))
            continue
        for p_name in t_params:
            if params.get(p_name, {}).get("paramtype") == "vlogparam" and not re.search(
                    r"\bparameter\b[^;,)]*\b%s\b" % re.escape(p_name), module_text):
                problems.append("target %s: vlogparam %s is not a parameter of module %s" % (t_name, p_name, top))

    if problems:
        for p in problems:
            print("check_fusesoc_core: %s: %s" % (shown, p))
        print("check_fusesoc_core: FAIL (%d problem%s)" % (len(problems), "" if len(problems) == 1 else "s"))
        return 1
    print("check_fusesoc_core: %s OK (%d files, %d targets, %d parameters)"
          % (shown, len(listed), len(targets), len(params)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
