<robot>
</robot extra="1">
