"""Trees that leave the building: BehaviorTree.CPP v4 XML (Groot2) out and in.

``model`` is the one registry of BT.CPP node types (tag, kind, ports, what the instance name
carries); it drives the exporter (``export``), the importer and its validation (``importer``), the
``TreeNodesModel`` Groot2 needs, the real-engine binding (``engine``, behaviortreepy) and the
mapping table of ``docs/interop.md``. ``names`` writes and reads the data custom nodes carry in
their names; ``replay`` plays a dialogue script with lingua, then again on the real engine.

Layering: this package reads trees, memory, world and domains, and replays dialogue scripts; the
CLI and the web viewer use it; nothing below imports it.
"""
