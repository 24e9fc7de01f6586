"""Code similarity across a class: which submissions share long runs of the same code.

Built on copydetect (winnowing, Schleimer, Wilkerson and Aiken 2003): each source file is
tokenised with pygments, so Python and Matlab alike, and names, strings and comments are
reduced to their kind (a renamed variable is still a V), then fingerprinted by its k-grams
of tokens; the fingerprints that winnowing keeps are compared between every two
submissions. What the starter files contain is boilerplate: every student starts from it,
so its k-grams never count.

Per pair: ``share_a`` is the part of a's fingerprinted code that matches b, ``share_b`` the
part of b's that matches a, and the score is the larger of the two (a copy padded with
code of its own still scores as what it copied). Each submission is read through
``snapshot_submission``, like every grading.

One change to copydetect's own procedure: its k-gram hash is Python's ``hash()``, which is
salted afresh in every process, so its fingerprints (and hence the shares) differ a little
from run to run. Here every k-gram is hashed with BLAKE2b, so the same class gives the same
figures, bit for bit, every time.
"""
from .compare import Pair, SubmissionCode, compare_all, load_submission
from .page import write_similarity

__all__ = ["Pair", "SubmissionCode", "compare_all", "load_submission", "write_similarity"]
