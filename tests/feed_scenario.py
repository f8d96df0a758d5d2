"""The small fed surface the feed and capacity tests share: S(3,3) of 0.3 m cells, exit
south, no objects at the start; ``FEED.format(rate=, inlets=, until=, duration=)``."""

FEED = """
[scenario]
name = "feed_s33"
[surface]
columns = 3
rows = 3
cell = [0.3, 0.3]
stroke = 0.1
[reference]
cell = [2, 1]
exit = "south"
[controller]
name = "wave"
period = 0.05
[objects]
count = 0
size = 0.03
[feed]
rate = {rate}
inlets = {inlets}
until = {until}
[run]
duration = {duration}
"""
