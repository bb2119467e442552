"""A stand-in for paraview.simple that records what open_in_paraview.py asks of ParaView and
checks it against the files: every file opened exists (a .pvd's snapshots too), every array the
script colours, thresholds or scales by is in the data it is applied to. Ranges (GetRange) are
computed from the files' values. The record is written as JSON to $MOCK_PARAVIEW_RECORD at exit
for check_paraview_script.py. Only the calls the script makes are here: a call to anything else
fails with AttributeError, as it would with a misspelt ParaView function."""

import atexit
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))
import vtk_xml  # noqa: E402  (tests/dem/io/paraview/vtk_xml.py)

RECORD = {"files": [], "sources": [], "shows": [], "luts": {}, "view": {}, "screenshots": [],
          "palette": None, "animation_time": None}


@atexit.register
def _write_record():
    path = os.environ.get("MOCK_PARAVIEW_RECORD")
    if path:
        with open(path, "w") as f:
            json.dump(RECORD, f, indent=1, default=lambda proxy: proxy.props)


class Proxy:
    """Properties set on a ParaView proxy, recorded."""

    def __init__(self, kind, **props):
        object.__setattr__(self, "props", {"kind": kind})
        for k, v in props.items():
            setattr(self, k, v)

    def __setattr__(self, key, value):
        self.props[key] = value

    def __getattr__(self, key):
        try:
            return self.props[key]
        except KeyError:
            raise AttributeError("mock ParaView: %s has no property %s read before it was set"
                                 % (self.props["kind"], key)) from None


class ArrayInfo:
    def __init__(self, tuples):
        self.tuples = tuples

    def GetRange(self, component=0):
        if component == -1:
            values = [math.sqrt(sum(c * c for c in t)) for t in self.tuples]
        else:
            values = [t[component] for t in self.tuples]
        return [min(values), max(values)] if values else [0.0, 1.0]


class Arrays:
    def __init__(self, arrays):
        self.arrays = arrays

    def __getitem__(self, name):
        if name not in self.arrays:
            raise AssertionError("mock ParaView: no array '%s' (the data has %s)"
                                 % (name, sorted(self.arrays)))
        return ArrayInfo(self.arrays[name])

    def keys(self):
        return list(self.arrays)


class Source(Proxy):
    def __init__(self, kind, data, **props):
        super().__init__(kind, **props)
        object.__setattr__(self, "data", data)
        RECORD["sources"].append(self.props)

    @property
    def PointData(self):
        return Arrays(self.data()["point"])

    @property
    def CellData(self):
        return Arrays(self.data()["cell"])

    def UpdatePipeline(self, time=None):
        self.props["updated_at"] = time


def _existing(path):
    if not os.path.isfile(path):
        raise AssertionError("mock ParaView: the script opens '%s', which does not exist" % path)
    RECORD["files"].append(os.path.abspath(path))
    return path


def XMLPolyDataReader(registrationName=None, FileName=None):
    files = FileName if isinstance(FileName, list) else [FileName]
    parsed = vtk_xml.read(_existing(files[0]))
    return Source("XMLPolyDataReader", lambda: parsed, registrationName=registrationName,
                  FileName=files)


def PVDReader(registrationName=None, FileName=None):
    entries = vtk_xml.pvd_entries(_existing(FileName))
    folder = os.path.dirname(FileName)
    for _, f in entries:
        _existing(os.path.join(folder, f))
    source = None

    def snapshot():  # the data at the time the pipeline was updated to (the first otherwise)
        t = source.props.get("updated_at")
        chosen = entries[0]
        for e in entries:
            if t is not None and e[0] <= t + 1e-12:
                chosen = e
        source.props["data_from"] = chosen[1]
        return vtk_xml.read(os.path.join(folder, chosen[1]))

    source = Source("PVDReader", snapshot, registrationName=registrationName, FileName=FileName,
                    TimestepValues=[t for t, _ in entries])
    return source


def Threshold(registrationName=None, Input=None):
    return Source("Threshold", Input.data, registrationName=registrationName,
                  Input=Input.props.get("registrationName"))


def Calculator(registrationName=None, Input=None):
    """Evaluates the one form of Function the script uses, max(ARRAY, CONSTANT), on cell data."""
    calc = None

    def data():
        d = Input.data()
        m = re.fullmatch(r"max\((\w+), *([-+0-9.eE]+)\)", calc.Function)
        if not m or calc.AttributeType != "Cell Data":
            raise AssertionError("mock ParaView: cannot evaluate Calculator %s on %s"
                                 % (calc.Function, calc.AttributeType))
        name, floor = m.group(1), float(m.group(2))
        if name not in d["cell"]:
            raise AssertionError("mock ParaView: Calculator reads no such cell array '%s'" % name)
        cells = dict(d["cell"])
        cells[calc.ResultArrayName] = [(max(v[0], floor),) for v in d["cell"][name]]
        return {"point": d["point"], "cell": cells, "comment": d["comment"]}

    calc = Source("Calculator", data, registrationName=registrationName,
                  Input=Input.props.get("registrationName"))
    return calc


def Glyph(registrationName=None, Input=None, GlyphType=None):
    glyph = Source("Glyph", Input.data, registrationName=registrationName,
                   Input=Input.props.get("registrationName"))
    glyph.GlyphType = Proxy(GlyphType)
    return glyph


def _check_array(source, association, name):
    kind = {"POINTS": "point", "CELLS": "cell"}[association]
    if name not in source.data()[kind]:
        raise AssertionError("mock ParaView: %s '%s' has no %s array '%s' (it has %s)"
                             % (source.props["kind"], source.props.get("registrationName"),
                                association, name, sorted(source.data()[kind])))


class Representation(Proxy):
    pass


def Show(source, view=None):
    if source.props["kind"] == "Threshold":
        _check_array(source, *source.Scalars)
    if source.props["kind"] == "Glyph":
        _check_array(source, *source.ScaleArray)
    rep = Representation("Representation", source=source.props.get("registrationName"))
    object.__setattr__(rep, "source", source)
    RECORD["shows"].append(rep.props)
    return rep


def ColorBy(rep, value):
    _check_array(rep.source, value[0], value[1])
    rep.ColorBy = list(value)


class TransferFunction(Proxy):
    def ApplyPreset(self, name, rescale):
        self.props["preset"] = name

    def RescaleTransferFunction(self, low, high):
        self.props["range"] = [low, high]


def GetColorTransferFunction(name):
    if name not in RECORD["luts"]:
        lut = TransferFunction("LookupTable", name=name)
        RECORD["luts"][name] = lut.props
        object.__setattr__(lut, "props", RECORD["luts"][name])
        _LUTS[name] = lut
    return _LUTS[name]


_LUTS = {}


def GetScalarBar(lut, view=None):
    bar = Proxy("ScalarBar")
    lut.props["scalar_bar"] = bar.props
    return bar


class View(Proxy):
    def ResetCamera(self, closest=False):
        self.props["reset_camera"] = True


_VIEW = None


def GetActiveViewOrCreate(kind):
    global _VIEW
    if _VIEW is None:
        _VIEW = View(kind)
        RECORD["view"] = _VIEW.props
    return _VIEW


def LoadPalette(name):
    RECORD["palette"] = name


class TimeKeeper(Proxy):
    def __setattr__(self, key, value):
        super().__setattr__(key, value)
        if key == "Time":
            RECORD["animation_time"] = value


_TIME_KEEPER = TimeKeeper("TimeKeeper")


def GetTimeKeeper():
    return _TIME_KEEPER


def Render(view=None):
    RECORD["view"]["rendered"] = True


def SaveScreenshot(filename, view=None, ImageResolution=None):
    RECORD["screenshots"].append({"file": filename, "resolution": ImageResolution})
