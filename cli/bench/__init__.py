"""``./legacygl bench``: the measuring instrument (time against error, Mesa in the same run,
cost growth, EEVEE's first frame, live editing). Not shipped in the extension (the
manifest excludes ``cli/``)."""
