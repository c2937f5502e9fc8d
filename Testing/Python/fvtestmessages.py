"""The error and warning observer of the Python tests: the texts of the
ErrorEvents and WarningEvents of the VTK objects it watches."""
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand


class Messages:
    """errors and warnings: the texts of the events, in order."""

    def __init__(self, *objects, priority=0.0):
        self.errors = []
        self.warnings = []
        for o in objects:
            self.watch(o, priority)

    def watch(self, obj, priority=0.0):
        """Observe the error and warning events of obj (at `priority`)."""
        obj.AddObserver(vtkCommand.ErrorEvent, self._on_error, priority)
        obj.AddObserver(vtkCommand.WarningEvent, self._on_warning, priority)
        return self

    @calldata_type(VTK_STRING)
    def _on_error(self, obj, event, text):
        self.errors.append(str(text))

    @calldata_type(VTK_STRING)
    def _on_warning(self, obj, event, text):
        self.warnings.append(str(text))
