"""A course's submission service settings: the course file (docs/course.md) and its roster."""
from .config import (DEFAULT_BUDGET_S, Course, CourseError, MailSettings, MonitorSettings, SmtpSettings,
                     load_course)
from .roster import Roster, RosterError, Student, read_roster

__all__ = ["Course", "CourseError", "MailSettings", "MonitorSettings", "SmtpSettings", "load_course",
           "DEFAULT_BUDGET_S", "Roster", "RosterError", "Student", "read_roster"]
