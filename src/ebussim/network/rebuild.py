"""Rebuilding a published SUMO scenario's network from its OSM source so that its routes fit again.

Some city scenarios publish their demand, stops and netconvert options but not the built net (MoST,
Monaco: ``most.net.xml`` is missing from the stored copy). Rebuilding the net is only useful if the
edge ids the routes name come out the same. Three steps, each checkable on its own:

1. :func:`renumber_osm_ways`: give the OSM ways the ids the scenario's own merge tool gave them
   (MoST: one counter, way ``k`` of the file in file order gets ``first_way_id + k``) and merge
   nodes that share latitude, longitude and elevation (what that tool did).
2. :func:`netconvert_config`: run netconvert on the scenario's own ``.netcfg`` (its type maps and
   options), the one place outside :mod:`ebussim.network.build` that runs netconvert.
3. :class:`RouteCheck` and :func:`repair_routes`: find the routes whose edges are unknown or not
   connected for their vehicle classes, and reconnect them with ``duarouter``: each broken route
   becomes a trip through all of its known edges as ``via`` (the workaround SUMO's maintainers give
   for keeping a route while closing its gaps, eclipse-sumo/sumo#8429, since ``--repair`` reroutes
   between stops). A route still broken after that is dropped by the caller, and counted.
"""

from __future__ import annotations

import gzip
from dataclasses import dataclass
from pathlib import Path

from lxml import etree

from ebussim.errors import ScenarioError
from ebussim.network.build import run_netconvert
from ebussim.sumo import run_tool


def _open(path: Path):
    return gzip.open(path, "rb") if path.suffix == ".gz" else open(path, "rb")


@dataclass(frozen=True)
class OsmRenumbering:
    """What :func:`renumber_osm_ways` did: counts and the id range given to the ways."""

    ways: int
    first_way_id: int
    last_way_id: int
    nodes: int
    nodes_merged: int
    relations: int


def renumber_osm_ways(src, dest, *, first_way_id: int) -> OsmRenumbering:
    """Write ``src`` (an ``.osm`` or ``.osm.gz``) to ``dest`` with way ``k`` (from 0, in file order)
    renumbered ``first_way_id + k`` and duplicate nodes merged.

    Nodes with the same ``lat``, ``lon`` and ``ele`` tag are one node: the first keeps its id, ways
    and relations refer to it, and a way's consecutive repeats of a node collapse to one. Relation
    members are renumbered with the ways they name (a member naming a way not in the file is an error).

    Raises
    ------
    ScenarioError
        when the file is not OSM XML or a relation names a way the file does not hold.
    """
    src, dest = Path(src), Path(dest)
    try:
        with _open(src) as fh:
            root = etree.parse(fh).getroot()
    except (etree.XMLSyntaxError, OSError) as e:
        raise ScenarioError(f"{src}: not a readable OSM file ({e}); give the scenario's OSM extract") from None
    if root.tag != "osm":
        raise ScenarioError(f"{src}: root element <{root.tag}>, not <osm>; give the scenario's OSM extract")
    first_of: dict[tuple, str] = {}
    node_id: dict[str, str] = {}
    nodes = root.findall("node")
    merged = 0
    for node in nodes:
        ele = next((t.get("v") for t in node.findall("tag") if t.get("k") == "ele"), None)
        key = (node.get("lat"), node.get("lon"), ele)
        keep = first_of.setdefault(key, node.get("id"))
        node_id[node.get("id")] = keep
        if keep != node.get("id"):
            root.remove(node)
            merged += 1
    ways = root.findall("way")
    way_id = {w.get("id"): str(first_way_id + k) for k, w in enumerate(ways)}
    for way in ways:
        way.set("id", way_id[way.get("id")])
        last = None
        for nd in way.findall("nd"):
            ref = node_id.get(nd.get("ref"), nd.get("ref"))
            if ref == last:
                way.remove(nd)
                continue
            nd.set("ref", ref)
            last = ref
    relations = root.findall("relation")
    for rel in relations:
        for m in rel.findall("member"):
            if m.get("type") == "way":
                if m.get("ref") not in way_id:
                    raise ScenarioError(f"{src}: relation {rel.get('id')} names way {m.get('ref')}, which the file "
                                        "does not hold; give the complete extract")
                m.set("ref", way_id[m.get("ref")])
            elif m.get("type") == "node":
                m.set("ref", node_id.get(m.get("ref"), m.get("ref")))
    etree.ElementTree(root).write(str(dest), xml_declaration=True, encoding="UTF-8")
    return OsmRenumbering(ways=len(ways), first_way_id=first_way_id, last_way_id=first_way_id + len(ways) - 1,
                          nodes=len(nodes) - merged, nodes_merged=merged, relations=len(relations))


def netconvert_config(netcfg, *, args=(), what: str = "") -> float:
    """Run netconvert on a ``.netcfg`` in its own folder (its relative paths resolve there), with
    ``args`` added (command-line options override the file's); return the wall time [s]."""
    netcfg = Path(netcfg)
    return run_netconvert(["-c", netcfg.name, *map(str, args)], cwd=netcfg.parent, what=what or netcfg.name)


class RouteCheck:
    """Whether routes are drivable on a net: every edge known, open to the vehicle classes, and each
    edge connected to the next by a lane-to-lane connection those classes may use (what a route needs
    for SUMO to drive it; on MoST, routes passing this check ran without a route error)."""

    def __init__(self, net_file):
        import sumolib

        self.net_file = Path(net_file)
        self.net = sumolib.net.readNet(str(self.net_file))

    def lane_ids(self) -> set:
        """Ids of the net's lanes (not the internal ones)."""
        return {lane.getID() for edge in self.net.getEdges() for lane in edge.getLanes()}

    def lane_length_m(self, lane_id: str) -> float:
        return self.net.getLane(lane_id).getLength()

    def known(self, edges) -> list:
        """``edges`` without the ids the net does not have."""
        return [e for e in edges if self.net.hasEdge(e)]

    def length_m(self, edges) -> float:
        """Summed length of the known edges of ``edges`` [m]."""
        return sum(self.net.getEdge(e).getLength() for e in self.known(edges))

    def problems(self, edges, vclasses) -> list[str]:
        """What keeps a vehicle of any of ``vclasses`` from driving ``edges`` (empty: drivable), in route
        order and, per edge, by class name."""
        vclasses = sorted(vclasses)
        out = [f"edge {e} is not in the net" for e in edges if not self.net.hasEdge(e)]
        route = [self.net.getEdge(e) for e in self.known(edges)]
        for edge in route:
            for vc in vclasses:
                if not edge.allows(vc):
                    out.append(f"edge {edge.getID()} is closed to {vc}")
        for a, b in zip(route, route[1:]):
            conns = a.getOutgoing().get(b, [])
            for vc in vclasses:
                if not any(c.getFromLane().allows(vc) and c.getToLane().allows(vc) for c in conns):
                    out.append(f"no connection {a.getID()} -> {b.getID()} for {vc}")
        return out


@dataclass(frozen=True)
class RouteToRepair:
    """One broken route, as duarouter is to route it: the vehicle's id and type, its edges (the
    known ones are kept as ``via``) and its stops in order, as ``(kind, id)`` pairs
    (``("busStop", "131165")``, ``("parkingArea", "1151")``)."""

    vehicle_id: str
    vehicle_type: str
    edges: tuple
    stops: tuple = ()


def repair_routes(check: RouteCheck, routes, *, additional_files, workdir) -> dict:
    """Reconnect broken routes with duarouter; returns ``vehicle_id -> repaired edges`` (a tuple), or
    None for a route duarouter could not build (check the results with :meth:`RouteCheck.problems`).

    Each route becomes ``<trip from=first via=... to=last>`` over its known edges with its stops, so
    duarouter fills only the gaps. ``additional_files`` give the vTypes and bus stops.
    """
    routes = list(routes)
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    trips = etree.Element("routes")
    for r in routes:
        known = check.known(r.edges)
        if not known:
            continue
        attrs = {"id": r.vehicle_id, "type": r.vehicle_type, "depart": "0", "from": known[0], "to": known[-1]}
        if len(known) > 2:
            attrs["via"] = " ".join(known[1:-1])
        trip = etree.SubElement(trips, "trip", attrs)
        for kind, stop_id in r.stops:
            etree.SubElement(trip, "stop", {kind: stop_id, "duration": "1"})
    trips_file, out_file = workdir / "repair.trips.xml", workdir / "repair.rou.xml"
    etree.ElementTree(trips).write(str(trips_file), xml_declaration=True, encoding="UTF-8", pretty_print=True)
    run_tool("duarouter", ["-n", check.net_file, "--route-files", trips_file,
                           "--additional-files", ",".join(str(a) for a in additional_files),
                           "--ignore-errors", "--no-step-log", "--no-warnings", "-o", out_file],
             cwd=workdir, what=f"{len(routes)} routes to repair")
    routed = {}
    for v in etree.parse(str(out_file)).getroot().iter("vehicle"):
        route = v.find("route")
        if route is not None:
            routed[v.get("id")] = tuple(route.get("edges").split())
    return {r.vehicle_id: routed.get(r.vehicle_id) for r in routes}
