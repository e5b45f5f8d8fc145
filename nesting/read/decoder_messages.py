"""What the image decoders say while decoding, sorted into losses and notes (issue #18).

libjpeg, libtiff and libpng write their complaints on stderr and go on; OpenCV then returns
an image. Some complaints mean that pixels were lost or invented: the decoder ran out of
data and filled the rest with grey, lost its place in the compressed stream, or stopped
with an error (libjpeg's "Corrupt JPEG data: premature end of data segment", "bad Huffman
code", "Premature end of JPEG file"; libtiff's errors such as "LZWDecode: Not enough data
at scanline 12"). A plan read from such an image is wrong, so :func:`lost_data` picks these
out and the reader refuses the file with the decoder's reason. The others (an extraneous
byte before a marker, a bad ICC profile, an ancillary PNG chunk with a bad CRC, an unknown
TIFF tag) leave the pixels as written; they become warnings.

What no decoder reports cannot be found here: see ``docs/guide/limits.md``.

Example
-------
>>> clean("[ERROR:0@0.2] global grfmt_tiff.cpp:117 TIFF_Error LZWDecode: Not enough data")
'libtiff error: LZWDecode: Not enough data'
>>> clean("imdecode_('x'): can't read data: OpenCV(5.1.0) /io/bitstrm.cpp:59: error: "
...       "(-2:Unspecified error) Unexpected end of input stream in function 'readBlock'")
'OpenCV: Unexpected end of input stream'
>>> lost_data(("Corrupt JPEG data: premature end of data segment", "libpng warning: iCCP"))
('Corrupt JPEG data: premature end of data segment',)
"""

from __future__ import annotations

import re

_OPENCV_PREFIX = re.compile(r"^\[\s*(?:ERROR|WARN|INFO|DEBUG)[^\]]*\]\s*(?:global\s+)?\S+:\d+\s+")
_CV_EXCEPTION = re.compile(r"^imdecode_.*?error: \(-?\d+:[^)]*\)\s*(.*?)(?: in function '[^']*')?$")
_TIFF = re.compile(r"^TIFF_(Error|Warning)\s+")
_LOSS = re.compile(
    r"premature end|bad huffman code|bad arithmetic code|instead of RST|Huffman table"
    r"|Invalid SOS|Inconsistent progression|libtiff error|Read error|Not enough data",
    re.IGNORECASE)


def clean(message: str) -> str:
    """A decoder's line without OpenCV's log prefix (an OpenCV exception as its reason only,
    without source paths); libtiff's ``TIFF_Error X`` as
    ``libtiff error: X`` (and its warnings as ``libtiff warning: X``)."""
    text = _OPENCV_PREFIX.sub("", " ".join(message.split()))
    text = _CV_EXCEPTION.sub(lambda m: f"OpenCV: {m.group(1)}", text)
    return _TIFF.sub(lambda m: f"libtiff {m.group(1).lower()}: ", text).strip()


def lost_data(messages: tuple[str, ...]) -> tuple[str, ...]:
    """The messages (cleaned) that say pixels were lost or invented while decoding."""
    return tuple(m for m in messages if _LOSS.search(m))
