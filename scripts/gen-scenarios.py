#!/usr/bin/env python3
"""Writes the family of intersection scenarios under scenarios/ (every one except the
hand-written `intersection`), then builds each net with netconvert.

    SUMO_HOME="$(scripts/install-sumo.sh)" .venv/bin/python scripts/gen-scenarios.py [NAME ...]

Each scenario is a SUMO plain-XML source set like scenarios/intersection: nodes, edges, types,
lane connections, crossings, the signal program, demand, the two configurations, and
`scenario.toml`. The committed sources are what `maip build-net` and the tests rebuild; this
script is how they were made, and the only place that knows the specs below.

The signal program needs netconvert's link indices, so a net is built twice: first without a
program (netconvert numbers the links), then with the program this script writes from those
numbers (tests check that the committed net is what the committed sources give).

Only the standard library is used; netconvert comes from SUMO_HOME.
"""

import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ARM_LENGTH = 150.0  # m: insertion well outside the 100 m area of interest
YELLOW_S = 3
ALL_RED_S = 2

# Movement letters of a lane's use: r right, s straight, l left.
# A spec: arms (angle in degrees counter-clockwise from east, lane use per incoming lane from
# the right, outgoing lanes, speed limit km/h, crosswalk, bike lane), the junction's position,
# its kind (signal plan or priority) and demand.
SPECS = {
    "t-junction": dict(
        doc="A T-junction: a two-lane main road east-west, a one-lane stem from the south "
        "(left and right only: no straight movement). Two-phase signal, permissive lefts, "
        "crosswalks over every arm, 40 km/h.",
        arms=[
            dict(name="E", angle=0, use=["s", "sl"], out=2, kmh=40, crosswalk=True),
            dict(name="W", angle=180, use=["rs", "s"], out=2, kmh=40, crosswalk=True),
            dict(name="S", angle=270, use=["rl"], out=1, kmh=40, crosswalk=True),
        ],
        plan=dict(kind="pairs", green=[30, 20], lefts="permissive", rights="yield"),
    ),
    "y-junction": dict(
        doc="A Y-junction of three one-lane arms 120 degrees apart, unsignalised: the "
        "north-east/south-west road has priority, the west arm yields. 50 km/h, no crosswalks.",
        arms=[
            dict(name="NE", angle=30, use=["rs"], out=1, kmh=50, crosswalk=False, priority=3),
            dict(name="SW", angle=210, use=["sl"], out=1, kmh=50, crosswalk=False, priority=3),
            dict(name="W", angle=150, use=["rl"], out=1, kmh=50, crosswalk=False, priority=1),
        ],
        plan=dict(kind="priority"),
    ),
    "skewed": dict(
        doc="A skewed four-arm junction (arms at 70 and 110 degrees to each other), two lanes "
        "in with a dedicated left lane, protected left phases before each through phase, "
        "95 s cycle, 50 km/h.",
        arms=[
            dict(name="E", angle=0, use=["rs", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="N", angle=70, use=["rs", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="W", angle=180, use=["rs", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="S", angle=250, use=["rs", "l"], out=2, kmh=50, crosswalk=True),
        ],
        plan=dict(kind="pairs", green=[30, 25], lefts="protected", left_green=10,
                  rights="yield"),
    ),
    "five-arm": dict(
        doc="Five arms 72 degrees apart (no straight movement: every path turns), two lanes in (right, left), each arm its own phase (split phasing), "
        "122 s cycle, 50 km/h, crosswalks on every arm.",
        arms=[
            dict(name="A", angle=10, use=["r", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="B", angle=82, use=["r", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="C", angle=154, use=["r", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="D", angle=226, use=["r", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="F", angle=298, use=["r", "l"], out=2, kmh=50, crosswalk=True),
        ],
        plan=dict(kind="split", green=[16, 16, 16, 16, 16]),
    ),
    "arterial": dict(
        doc="A wide junction of a four-lane 60 km/h arterial (dedicated right and left lanes, "
        "two through lanes) and a three-lane 50 km/h cross street; protected lefts on the "
        "arterial, permissive on the cross street, 97 s cycle.",
        arms=[
            dict(name="E", angle=0, use=["r", "s", "s", "l"], out=3, kmh=60, crosswalk=True),
            dict(name="N", angle=90, use=["rs", "s", "sl"], out=2, kmh=50, crosswalk=True),
            dict(name="W", angle=180, use=["r", "s", "s", "l"], out=3, kmh=60, crosswalk=True),
            dict(name="S", angle=270, use=["rs", "s", "sl"], out=2, kmh=50, crosswalk=True),
        ],
        plan=dict(kind="pairs", green=[40, 30], lefts=["protected", "permissive"],
                  left_green=12, rights="yield"),
    ),
    "compact": dict(
        doc="A compact four-arm junction of one-lane 30 km/h streets, two-phase with a "
        "leading pedestrian interval (crosswalks green 4 s before the parallel traffic), "
        "58 s cycle.",
        arms=[
            dict(name="E", angle=0, use=["rsl"], out=1, kmh=30, crosswalk=True, width=3.0),
            dict(name="N", angle=90, use=["rsl"], out=1, kmh=30, crosswalk=True, width=3.0),
            dict(name="W", angle=180, use=["rsl"], out=1, kmh=30, crosswalk=True, width=3.0),
            dict(name="S", angle=270, use=["rsl"], out=1, kmh=30, crosswalk=True, width=3.0),
        ],
        plan=dict(kind="pairs", green=[20, 20], lefts="permissive", rights="yield", lpi=4),
    ),
    "offset": dict(
        doc="A four-arm junction whose opposite arms are not aligned (175 and 182 degrees "
        "apart) and gain a lane on the far side: straight paths run a gentle S through the "
        "junction. Crosswalks only over the north and south arms; 75 s cycle.",
        arms=[
            dict(name="E", angle=2, use=["rs", "sl"], out=3, kmh=50, crosswalk=False),
            dict(name="N", angle=88, use=["rs", "sl"], out=2, kmh=50, crosswalk=True),
            dict(name="W", angle=177, use=["rs", "sl"], out=3, kmh=50, crosswalk=False),
            dict(name="S", angle=270, use=["rs", "sl"], out=2, kmh=50, crosswalk=True),
        ],
        plan=dict(kind="pairs", green=[35, 30], lefts="permissive", rights="yield"),
    ),
    "bike-lanes": dict(
        doc="A four-arm junction with bicycle lanes on every arm and a bicycle signal that "
        "turns green 3 s before the vehicles beside it (cyclists ride straight on); two lanes "
        "in (shared), 86 s cycle, 40 km/h. SUMO lets right-turning cars and cyclists touch "
        "in the junction now and then (collisions, flagged in the episodes).",
        arms=[
            dict(name="E", angle=0, use=["rs", "sl"], out=2, kmh=40, crosswalk=True, bike=True),
            dict(name="N", angle=90, use=["rs", "sl"], out=2, kmh=40, crosswalk=True, bike=True),
            dict(name="W", angle=180, use=["rs", "sl"], out=2, kmh=40, crosswalk=True, bike=True),
            dict(name="S", angle=270, use=["rs", "sl"], out=2, kmh=40, crosswalk=True, bike=True),
        ],
        plan=dict(kind="pairs", green=[35, 35], lefts="permissive", rights="yield", bike_lead=3),
        bikes=True,
    ),
    "side-road": dict(
        doc="A signalised four-arm junction with a second, unsignalised junction inside the "
        "area: a one-lane side road joins the east arm 32 m from the centre (right in, right "
        "out, left in and out, yielding). Two-phase, permissive lefts, 50 km/h.",
        arms=[
            dict(name="E", angle=0, use=["rs", "sl"], out=2, kmh=50, crosswalk=True,
                 side=dict(at=32.0, name="D", side_angle=90, kmh=30)),
            dict(name="N", angle=90, use=["rs", "sl"], out=2, kmh=50, crosswalk=True),
            dict(name="W", angle=180, use=["rs", "sl"], out=2, kmh=50, crosswalk=True),
            dict(name="S", angle=270, use=["rs", "sl"], out=2, kmh=50, crosswalk=True),
        ],
        plan=dict(kind="pairs", green=[32, 28], lefts="permissive", rights="yield"),
    ),
    "priority": dict(
        doc="An unsignalised four-arm junction: a two-lane 50 km/h priority road east-west "
        "and a one-lane 30 km/h minor road north-south that yields (right before left does "
        "not apply; SUMO's priority rules). Crosswalks over the minor road.",
        arms=[
            dict(name="E", angle=0, use=["rs", "sl"], out=2, kmh=50, crosswalk=False, priority=3),
            dict(name="N", angle=90, use=["rsl"], out=1, kmh=30, crosswalk=True, priority=1),
            dict(name="W", angle=180, use=["rs", "sl"], out=2, kmh=50, crosswalk=False, priority=3),
            dict(name="S", angle=270, use=["rsl"], out=1, kmh=30, crosswalk=True, priority=1),
        ],
        plan=dict(kind="priority"),
    ),
    "protected-t": dict(
        doc="A T-junction with a dedicated, protected left-turn lane on the main road: the "
        "west approach's lefts get their own stage, then the through stage, then the stem's "
        "lefts and its rights: four stages, 90 s cycle, 50 km/h.",
        arms=[
            dict(name="E", angle=0, use=["r", "s"], out=1, kmh=50, crosswalk=True),
            dict(name="W", angle=180, use=["s", "l"], out=1, kmh=50, crosswalk=True),
            dict(name="N", angle=90, use=["r", "l"], out=1, kmh=50, crosswalk=True),
        ],
        plan=dict(kind="pairs", green=[30, 20], lefts="protected", left_green=10,
                  rights="yield"),
    ),
    "far-origin": dict(
        doc="A four-arm junction at (5240, -3170) in its net's own frame, as a city map puts "
        "it: three lanes in (right+straight, straight, dedicated left), two out, protected "
        "lefts on one axis, 85 s cycle, 50 km/h.",
        centre=(5240.0, -3170.0),
        arms=[
            dict(name="E", angle=5, use=["rs", "s", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="N", angle=95, use=["rs", "s", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="W", angle=185, use=["rs", "s", "l"], out=2, kmh=50, crosswalk=True),
            dict(name="S", angle=275, use=["rs", "s", "l"], out=2, kmh=50, crosswalk=True),
        ],
        plan=dict(kind="pairs", green=[30, 30], lefts=["protected", "permissive"],
                  left_green=10, rights="yield"),
    ),
    "wide-y": dict(
        doc="Three arms at 0, 110 and 235 degrees (every movement a turn), two to three lanes, each arm its own "
        "phase (no conflicting greens), 83 s cycle, 60 km/h; a wide junction area.",
        arms=[
            dict(name="E", angle=0, use=["r", "l"], out=2, kmh=60, crosswalk=True),
            dict(name="NW", angle=110, use=["r", "l"], out=2, kmh=60, crosswalk=True),
            dict(name="SW", angle=235, use=["r", "l", "l"], out=2, kmh=60, crosswalk=False),
        ],
        plan=dict(kind="split", green=[17, 17, 17]),
    ),
}

CARS = """    <vTypeDistribution id="cars">
        <vType id="compact"  probability="0.30" vClass="passenger" length="3.8" width="1.7" accel="2.9" decel="4.8" minGap="2.0" tau="1.0" speedFactor="normc(1.00,0.08,0.8,1.2)" impatience="0.2" jmTimegapMinor="3.0"/>
        <vType id="sedan"    probability="0.30" vClass="passenger" length="4.7" width="1.8" accel="2.6" decel="4.5" minGap="2.5" tau="1.1" speedFactor="normc(1.00,0.10,0.8,1.2)" impatience="0.1" jmTimegapMinor="3.5"/>
        <vType id="suv"      probability="0.15" vClass="passenger" length="5.0" width="2.0" accel="2.2" decel="4.2" minGap="2.5" tau="1.3" speedFactor="normc(0.95,0.08,0.8,1.2)" impatience="0.0" jmTimegapMinor="4.0"/>
        <vType id="sporty"   probability="0.10" vClass="passenger" length="4.4" width="1.8" accel="3.6" decel="5.5" minGap="1.5" tau="0.8" speedFactor="normc(1.10,0.08,0.9,1.3)" impatience="0.6" jmTimegapMinor="2.5"/>
        <vType id="cautious" probability="0.10" vClass="passenger" length="4.5" width="1.8" accel="1.8" decel="3.8" minGap="3.0" tau="1.6" speedFactor="normc(0.85,0.06,0.7,1.0)" impatience="0.0" jmTimegapMinor="5.0"/>
        <vType id="van"      probability="0.05" vClass="delivery"  length="6.5" width="2.1" accel="1.6" decel="4.0" minGap="2.5" tau="1.4" speedFactor="normc(0.90,0.06,0.75,1.05)" impatience="0.1" jmTimegapMinor="4.5"/>
    </vTypeDistribution>
    <vTypeDistribution id="walkers">
        <vType id="ped_slow"   probability="0.25" vClass="pedestrian" length="0.3" width="0.5" speed="0.9" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="ped_normal" probability="0.55" vClass="pedestrian" length="0.3" width="0.5" speed="1.3" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="ped_fast"   probability="0.20" vClass="pedestrian" length="0.3" width="0.5" speed="1.8" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
    </vTypeDistribution>
"""
BIKES = """    <vTypeDistribution id="bikes">
        <vType id="bike_slow" probability="0.5" vClass="bicycle" length="1.7" width="0.65" maxSpeed="4.5" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="bike_fast" probability="0.5" vClass="bicycle" length="1.8" width="0.65" maxSpeed="6.5" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
    </vTypeDistribution>
"""

# veh/h per movement of one lane allowing it, at scale 1.
RATE = {"s": 100.0, "l": 45.0, "r": 75.0}


def wrap(a):
    """Degrees into (-180, 180]."""
    a = math.fmod(a, 360.0)
    if a > 180:
        a -= 360
    if a <= -180:
        a += 360
    return a


def turns(arms):
    """Per arm index: {letter: [target arm indices]} from the arms' angles."""
    out = []
    for i, a in enumerate(arms):
        heading = a["angle"] + 180.0
        t = {"s": [], "l": [], "r": []}
        for j, b in enumerate(arms):
            if i == j:
                continue
            turn = wrap(b["angle"] - heading)
            if abs(turn) <= 35.0:
                t["s"].append(j)
            elif turn > 0:
                t["l"].append(j)
            else:
                t["r"].append(j)
        out.append(t)
    return out


def lanes_offset(arm):
    """Index of the first vehicle lane: the sidewalk is lane 0, then a bike lane if any."""
    return 1 + (1 if arm.get("bike") else 0)


def node_id(arm):
    return arm["name"]


def in_edge(arm):
    return f"{arm['name']}2J"


def out_edge(arm):
    return f"J2{arm['name']}"


def write(path, text):
    path.write_text(text)


def sources(name, spec):
    """Writes the plain XML sources (without the program) and returns the file names."""
    d = ROOT / "scenarios" / name
    d.mkdir(parents=True, exist_ok=True)
    cx, cy = spec.get("centre", (0.0, 0.0))
    arms = spec["arms"]
    signal = spec["plan"]["kind"] != "priority"
    kind = "traffic_light" if signal else "priority"
    nodes = [f'    <node id="J" x="{cx:.2f}" y="{cy:.2f}" type="{kind}"' + (' tl="J"/>' if signal else "/>")]
    edges, types = [], []
    for a in arms:
        r = math.radians(a["angle"])
        ex, ey = cx + ARM_LENGTH * math.cos(r), cy + ARM_LENGTH * math.sin(r)
        t_in, t_out = f"{a['name']}_in", f"{a['name']}_out"
        width = a.get("width", 3.2)
        bike = ' bikeLaneWidth="1.5"' if a.get("bike") else ""
        prio = a.get("priority", 2)
        for tid, n in ((t_in, len(a["use"])), (t_out, a["out"])):
            types.append(
                f'    <type id="{tid}" numLanes="{n}" speed="{a["kmh"] / 3.6:.2f}" width="{width}" '
                f'sidewalkWidth="2.0"{bike} priority="{prio}"/>'
            )
        side = a.get("side")
        if side:
            # A second junction K on this arm, with a side road.
            kx, ky = cx + side["at"] * math.cos(r), cy + side["at"] * math.sin(r)
            sr = math.radians(side["side_angle"])
            sx, sy = kx + ARM_LENGTH * math.cos(sr), ky + ARM_LENGTH * math.sin(sr)
            nodes.append(f'    <node id="K" x="{kx:.2f}" y="{ky:.2f}" type="priority"/>')
            nodes.append(f'    <node id="{side["name"]}" x="{sx:.2f}" y="{sy:.2f}" type="dead_end"/>')
            types.append(
                f'    <type id="side" numLanes="1" speed="{side["kmh"] / 3.6:.2f}" width="3.0" '
                f'sidewalkWidth="2.0" priority="1"/>'
            )
            edges += [
                f'    <edge id="{a["name"]}2K" from="{a["name"]}" to="K" type="{t_in}"/>',
                f'    <edge id="K2J" from="K" to="J" type="{t_in}"/>',
                f'    <edge id="J2K" from="J" to="K" type="{t_out}"/>',
                f'    <edge id="K2{a["name"]}" from="K" to="{a["name"]}" type="{t_out}"/>',
                f'    <edge id="{side["name"]}2K" from="{side["name"]}" to="K" type="side"/>',
                f'    <edge id="K2{side["name"]}" from="K" to="{side["name"]}" type="side"/>',
            ]
        else:
            edges += [
                f'    <edge id="{in_edge(a)}" from="{a["name"]}" to="J" type="{t_in}"/>',
                f'    <edge id="{out_edge(a)}" from="J" to="{a["name"]}" type="{t_out}"/>',
            ]
        nodes.append(f'    <node id="{node_id(a)}" x="{ex:.2f}" y="{ey:.2f}" type="dead_end"/>')

    # Lane connections at J from each lane's use.
    tt = turns(arms)
    cons = []
    for i, a in enumerate(arms):
        n_in = len(a["use"])
        off = lanes_offset(a)
        frm = "K2J" if a.get("side") else in_edge(a)
        straight_lanes = [k for k, u in enumerate(a["use"]) if "s" in u]
        for k, use in enumerate(a["use"]):
            for letter in use:
                targets = tt[i][letter]
                if not targets:
                    sys.exit(f"{name}: arm {a['name']} lane {k} uses {letter!r}, which it cannot take")
                for j in targets:
                    b = arms[j]
                    to = "J2K" if b.get("side") else out_edge(b)
                    boff = lanes_offset(b)
                    if letter == "r":
                        tl = 0
                    elif letter == "l":
                        tl = b["out"] - 1
                    else:
                        rank = straight_lanes.index(k)
                        tl = min(rank + max(0, b["out"] - len(straight_lanes)) // 2, b["out"] - 1)
                    cons.append(
                        f'    <connection from="{frm}" to="{to}" fromLane="{off + k}" toLane="{boff + tl}"/>'
                    )
        if a.get("bike"):
            for j in tt[i]["s"]:
                b = arms[j]
                to = "J2K" if b.get("side") else out_edge(b)
                cons.append(f'    <connection from="{frm}" to="{to}" fromLane="1" toLane="1"/>')
    for a in arms:
        if a["crosswalk"]:
            e_in = "K2J" if a.get("side") else in_edge(a)
            e_out = "J2K" if a.get("side") else out_edge(a)
            cons.append(f'    <crossing node="J" edges="{e_in} {e_out}" width="4.0"/>')

    hdr = '<?xml version="1.0" encoding="UTF-8"?>\n<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->\n'
    write(d / f"{name}.nod.xml", hdr + "<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n")
    write(d / f"{name}.edg.xml", hdr + "<edges>\n" + "\n".join(edges) + "\n</edges>\n")
    write(d / f"{name}.typ.xml", hdr + "<types>\n" + "\n".join(types) + "\n</types>\n")
    write(d / f"{name}.con.xml", hdr + "<connections>\n" + "\n".join(cons) + "\n</connections>\n")
    return d


def netccfg(name, d, with_tll):
    tll = f'        <tllogic-files value="{name}.tll.xml"/>\n' if with_tll else ""
    write(
        d / f"{name}.netccfg",
        f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- netconvert -c {name}.netccfg builds {name}.net.xml from the plain XML sources. -->
<configuration>
    <input>
        <node-files value="{name}.nod.xml"/>
        <edge-files value="{name}.edg.xml"/>
        <connection-files value="{name}.con.xml"/>
        <type-files value="{name}.typ.xml"/>
{tll}    </input>
    <output>
        <output-file value="{name}.net.xml"/>
    </output>
    <processing>
        <no-turnarounds value="true"/>
        <walkingareas value="true"/>
        <offset.disable-normalization value="true"/>
    </processing>
    <report>
        <no-warnings value="false"/>
    </report>
</configuration>
""",
    )


def without_header(text):
    """netconvert's output less its leading comment (a time stamp and the options)."""
    return text[text.find("-->") + 3:]


def netconvert(d, name):
    exe = Path(os.environ["SUMO_HOME"]) / "bin" / "netconvert"
    subprocess.run([str(exe), "-c", f"{name}.netccfg"], cwd=d, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def links(d, name, arms):
    """(index, kind, arm index, letter) per link of J from the first-pass net; kind is
    'car', 'bike' or 'walk' (letter: the crossed arm for crossings)."""
    net = ET.parse(d / f"{name}.net.xml").getroot()
    lanes = {}
    for e in net.iter("edge"):
        for l in e.iter("lane"):
            lanes[l.get("id")] = l.get("allow") or ""
    arm_of = {}
    for i, a in enumerate(arms):
        arm_of["K2J" if a.get("side") else in_edge(a)] = i
        arm_of["J2K" if a.get("side") else out_edge(a)] = i
    crossing_arm = {}
    for e in net.iter("edge"):
        if e.get("function") == "crossing":
            crossed = e.get("crossingEdges").split()
            crossing_arm[e.get("id")] = arm_of[crossed[0]]
    out = []
    for c in net.iter("connection"):
        if c.get("tl") != "J":
            continue
        idx = int(c.get("linkIndex"))
        if c.get("to") in crossing_arm:
            out.append((idx, "walk", crossing_arm[c.get("to")], None))
            continue
        if c.get("from") not in arm_of:
            continue
        lane = f"{c.get('from')}_{c.get('fromLane')}"
        kind = "bike" if lanes.get(lane) == "bicycle" else "car"
        letter = {"s": "s", "l": "l", "L": "l", "r": "r", "R": "r"}.get(c.get("dir"), "s")
        out.append((idx, kind, arm_of[c.get("from")], letter))
    return sorted(set(out))


def program(name, spec, link_list):
    """The signal program: stages of served (arm, letters), each followed by yellow and
    all-red for the links that lose green."""
    plan = spec["plan"]
    arms = spec["arms"]
    n = max(i for i, *_ in link_list) + 1
    # Stages: (name, green s, {arm: (letters 'G', letters 'g')}, walking arms).
    stages = []
    if plan["kind"] == "split":
        for i, a in enumerate(arms):
            # Each arm alone, every movement protected; its turns cross other arms'
            # crosswalks, so pedestrians get a stage of their own (all crosswalks at once).
            stages.append((f"{a['name']} green", plan["green"][i], {i: ("slr", "")}, []))
        if any(a["crosswalk"] for a in arms):
            stages.append(("pedestrians", 12, {}, [i for i, a in enumerate(arms) if a["crosswalk"]]))
    else:
        pairs = pair_arms(arms)
        lefts = plan.get("lefts", "permissive")
        for p, group in enumerate(pairs):
            mode = lefts[p] if isinstance(lefts, list) else lefts
            # Crosswalks over the arms not in this group walk while it has green.
            walk = [i for i, a in enumerate(arms) if a["crosswalk"] and i not in group]
            if mode == "protected":
                stages.append((f"{'+'.join(arms[i]['name'] for i in group)} lefts",
                               plan.get("left_green", 10), {i: ("l", "") for i in group}, []))
                served = {i: ("s", "r") for i in group}
            else:
                served = {i: ("s", "lr") for i in group}
            if plan.get("rights") == "free":
                served = {i: (g, m.replace("r", "")) for i, (g, m) in served.items()}
            stages.append((f"{'+'.join(arms[i]['name'] for i in group)} green",
                           plan["green"][p], served, walk))
    free_right = plan.get("rights") == "free"
    lpi = plan.get("lpi", 0)
    bike_lead = plan.get("bike_lead", 0)

    def state(served, walk, colour_of_served, walk_colour, bike_colour=None):
        s = []
        for i in range(n):
            li = next(((k, arm, letter) for idx, k, arm, letter in link_list if idx == i), None)
            if li is None:
                s.append("r")
                continue
            k, arm, letter = li
            if k == "walk":
                s.append(walk_colour if arm in walk else "r")
                continue
            if k == "car" and letter == "r" and free_right:
                s.append("g")
                continue
            g, minor = served.get(arm, ("", ""))
            if k == "bike":
                # Cyclists go straight or right with priority over turning cars ('G').
                s.append((bike_colour or colour_of_served("G")) if arm in served else "r")
                continue
            if letter in g:
                s.append(colour_of_served("G"))
            elif letter in minor:
                s.append(colour_of_served("g"))
            else:
                s.append("r")
        return "".join(s)

    phases = []
    for sname, green, served, walk in stages:
        if lpi and walk:
            phases.append((lpi, state({}, walk, lambda c: c, "G"), f"{sname}: leading pedestrian interval"))
        if bike_lead:
            phases.append((bike_lead, state(served, [], lambda c: "r", "r", bike_colour="G"),
                           f"{sname}: bicycles lead"))
        walk_s = max(0, green - 5)
        phases.append((walk_s, state(served, walk, lambda c: c, "G"), sname))
        phases.append((green - walk_s, state(served, walk, lambda c: c, "r"), f"{sname}, pedestrian clearance"))
        phases.append((YELLOW_S, state(served, walk, lambda c: "y", "r"), f"{sname} yellow"))
        phases.append((ALL_RED_S, state({}, [], lambda c: "r", "r"), "all red"))
    rows = "\n".join(
        f'        <phase duration="{dur}" state="{st}" name="{nm}"/>' for dur, st, nm in phases if dur > 0
    )
    cycle = sum(dur for dur, _, _ in phases)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; {cycle} s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
{rows}
    </tlLogic>
</tlLogics>
"""


def pair_arms(arms):
    """Groups of arms that share green: the most nearly opposite pairs, then singles."""
    left = list(range(len(arms)))
    groups = []
    while len(left) >= 2:
        best = None
        for x in left:
            for y in left:
                if x < y:
                    dev = abs(abs(wrap(arms[x]["angle"] - arms[y]["angle"])) - 180)
                    if dev <= 35 and (best is None or dev < best[0]):
                        best = (dev, x, y)
        if best is None:
            break
        groups.append([best[1], best[2]])
        left = [i for i in left if i not in best[1:]]
    groups += [[i] for i in left]
    return groups


def demand(name, spec, d):
    """Poisson flows over every movement, pedestrians over each crosswalk, bicycles."""
    arms = spec["arms"]
    tt = turns(arms)
    lines = ["<routes>", f"    <!-- Demand at density scale 1.0; per lane allowing a movement: "
             f"{RATE['s']:.0f} veh/h straight, {RATE['l']:.0f} left, {RATE['r']:.0f} right. -->",
             CARS.rstrip("\n")]
    if spec.get("bikes"):
        lines.append(BIKES.rstrip("\n"))
    entry = lambda a: f"{a['name']}2K" if a.get("side") else in_edge(a)
    exit_ = lambda a: f"K2{a['name']}" if a.get("side") else out_edge(a)
    for i, a in enumerate(arms):
        for letter in "slr":
            lanes = sum(1 for u in a["use"] if letter in u)
            for j in tt[i][letter]:
                if lanes == 0:
                    continue
                rate = RATE[letter] * lanes / len(tt[i][letter]) / 3600.0
                b = arms[j]
                fid = f"{a['name']}_{b['name']}"
                lines.append(
                    f'    <flow id="{fid}" type="cars" begin="0" end="1e6" period="exp({rate:.5f})" '
                    f'from="{entry(a)}" to="{exit_(b)}" departLane="best" departSpeed="max" departPos="base"/>'
                )
        side = a.get("side")
        if side:
            # Into and out of the side road, from and to every other arm.
            for j, b in enumerate(arms):
                if j == i:
                    continue
                lines.append(
                    f'    <flow id="{side["name"]}_{b["name"]}" type="cars" begin="0" end="1e6" '
                    f'period="exp(0.00833)" from="{side["name"]}2K" to="{exit_(b)}" departLane="best" departSpeed="max"/>'
                )
                lines.append(
                    f'    <flow id="{b["name"]}_{side["name"]}" type="cars" begin="0" end="1e6" '
                    f'period="exp(0.00833)" from="{entry(b)}" to="K2{side["name"]}" departLane="best" departSpeed="max"/>'
                )
        if spec.get("bikes"):
            for letter in "s":
                for j in tt[i][letter]:
                    b = arms[j]
                    lines.append(
                        f'    <flow id="bike_{a["name"]}_{b["name"]}" type="bikes" begin="0" end="1e6" '
                        f'period="exp(0.00833)" from="{entry(a)}" to="{exit_(b)}" departLane="best" departSpeed="max"/>'
                    )
    for a in arms:
        if not a["crosswalk"]:
            continue
        e_in = "K2J" if a.get("side") else in_edge(a)
        e_out = "J2K" if a.get("side") else out_edge(a)
        for tag, frm, to in (("a", e_out, e_in), ("b", e_in, e_out)):
            lines.append(
                f'    <personFlow id="walk_{a["name"]}{tag}" type="walkers" begin="0" end="1e6" period="exp(0.01)" '
                f'departPos="{"12" if tag == "a" else "-12"}">\n'
                f'        <walk from="{frm}" to="{to}" arrivalPos="{"-12" if tag == "a" else "12"}"/>\n'
                f"    </personFlow>"
            )
    lines.append("</routes>")
    write(d / f"{name}.rou.xml", '<?xml version="1.0" encoding="UTF-8"?>\n<!-- Written by scripts/gen-scenarios.py. -->\n' + "\n".join(lines) + "\n")
    write(
        d / f"{name}.sumocfg",
        f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- The scene's simulation settings. `maip simulate` adds the seed, duration, density scale and
     the output files on the command line. -->
<configuration>
    <input>
        <net-file value="{name}.net.xml"/>
        <route-files value="{name}.rou.xml"/>
    </input>
    <time>
        <step-length value="0.2"/>
    </time>
    <processing>
        <collision.check-junctions value="true"/>
        <collision.action value="warn"/>
        <time-to-teleport value="120"/>
        <pedestrian.model value="striping"/>
    </processing>
    <report>
        <no-step-log value="true"/>
        <duration-log.disable value="true"/>
    </report>
</configuration>
""",
    )


def scenario_toml(name, spec, d):
    doc = "\n".join("# " + line for line in wrap_text(spec["doc"], 96))
    write(
        d / "scenario.toml",
        f"""{doc}
# Written by scripts/gen-scenarios.py.
id = "{name}"
sumocfg = "{name}.sumocfg"
netccfg = "{name}.netccfg"
net = "{name}.net.xml"
junction = "J"
aoi_half_size_m = 50.0
warmup_s = 120.0

# Signal groups are derived from the program (links that show the same colours in every phase
# form a group; see src/map/signals.rs).

[density]
default = 1.0
dense = 3.0

[splits]
episode_s = 1000.0
train = [1, 2, 3, 4]
validation = [101]
test = [9001, 9002]
""",
    )


def wrap_text(text, width):
    words, lines, cur = text.split(), [], ""
    for w in words:
        if len(cur) + len(w) + 1 > width:
            lines.append(cur)
            cur = w
        else:
            cur = f"{cur} {w}".strip()
    return lines + [cur]


def main():
    names = sys.argv[1:] or list(SPECS)
    for name in names:
        spec = SPECS[name]
        net = ROOT / "scenarios" / name / f"{name}.net.xml"
        before = net.read_text() if net.exists() else None
        d = sources(name, spec)
        tll = d / f"{name}.tll.xml"
        signal = spec["plan"]["kind"] != "priority"
        netccfg(name, d, with_tll=False)
        if tll.exists():
            tll.unlink()
        netconvert(d, name)
        if signal:
            write(tll, program(name, spec, links(d, name, spec["arms"])))
            netccfg(name, d, with_tll=True)
            netconvert(d, name)
        # A net whose body did not change keeps its file, header and all.
        if before is not None and without_header(before) == without_header(net.read_text()):
            net.write_text(before)
        demand(name, spec, d)
        scenario_toml(name, spec, d)
        print(f"{name}: {d.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
