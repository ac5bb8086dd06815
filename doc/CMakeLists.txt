# documentation targets come with the manual issue
