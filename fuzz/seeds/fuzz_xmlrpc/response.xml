<?xml version="1.0" encoding="UTF-8"?>
<methodResponse>
<params>
<param><value><struct>
<member><name>shot_available</name>
<value><boolean>0</boolean></value></member>
</struct></value></param>
</params>
</methodResponse>
