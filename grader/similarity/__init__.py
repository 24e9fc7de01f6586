"""Code similarity across a class: which files of two submissions share long runs of code.

Each source file (``.py`` or ``.m``) is read as tokens in which comments and layout are
dropped and names, numbers and strings reduced to their kind (tokens.py), so that a copy
with renamed variables, new gains and new comments reads as the original. Every run of
K_TOKENS tokens is hashed (fingerprints.py); the runs two files share, outside template code
(the starter, a course's older template, and what most of the class has: loading.py), are
the matching regions. Every file of a submission is compared with every file of every other,
names aside, and the submission pairs are ranked by their most similar file pair, with the
whole-submission figure beside it (compare.py). similarity.json (record.py) and the page of
the most similar pairs side by side (page.py) are what ``grader similarity`` writes. The
method is written here, after the winnowing paper's k-gram fingerprints (Schleimer,
Wilkerson and Aiken, 2003) with every k-gram kept.
"""
from .compare import FilePair, Pair, compare_all
from .loading import SubmissionCode, load_submission
from .page import write_page
from .record import write_record
from .run import ClassComparison, compare_class
from .tokens import SimilarityUnavailable

__all__ = ["ClassComparison", "FilePair", "Pair", "SimilarityUnavailable", "SubmissionCode", "compare_all",
           "compare_class", "load_submission", "write_page", "write_record"]
