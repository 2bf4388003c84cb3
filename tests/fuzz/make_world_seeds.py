#!/usr/bin/env python3
"""Writes tests/fuzz/corpus/world_loader/*.xml: each world of worlds/ as one self-contained MJCF
string (the fuzzer's VFS holds one file), its semantic classes inlined without textures or
materials and without the robot, so that MuJoCo compiles it in about a millisecond."""
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests/fuzz/corpus/world_loader"
CLASSES = """  <size nuser_geom="1"/>
  <default>
    <default class="world">
      <geom contype="1" conaffinity="2" condim="3"/>
      <site type="sphere" size="0.08"/>
      <default class="support"><geom user="1" type="box"/></default>
      <default class="stair"><geom user="2" type="box"/></default>
      <default class="rung"><geom user="3" type="cylinder" size="0.02"/></default>
      <default class="handrail"><geom user="4" type="cylinder" size="0.02"/></default>
      <default class="crawl_zone"><geom user="5" type="box" contype="0" conaffinity="0"/></default>
      <default class="obstacle"><geom user="6" type="box"/></default>
    </default>
  </default>
"""


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for world in sorted((ROOT / "worlds").glob("*.xml")):
        xml = world.read_text()
        xml = re.sub(r"<!--.*?-->", "", xml, flags=re.S)
        xml = re.sub(r'\s*<include file="common/world_common.xml"/>', "\n" + CLASSES, xml)
        xml = re.sub(r'\s*<include file="[^"]*mhi_humanoid.xml"/>', "", xml)
        xml = re.sub(r'\s(material|rgba)="[^"]*"', "", xml)
        xml = re.sub(r"\s*<(light|camera)\b[^>]*/>", "", xml)
        xml = re.sub(r"\n\s*\n+", "\n", xml)
        (OUT / world.name).write_text(xml)


if __name__ == "__main__":
    main()
